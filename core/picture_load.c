/* load_image("brick.png") -> {width = w, height = h, data = bytes,
 * format = GL_RGBA, type = GL_UNSIGNED_BYTE}
 *
 * A PNG from the script's folder, decoded by libpng to 8-bit RGBA, rows
 * as the file stores them, top row first: the bytes C gets from libpng's
 * png_image_finish_read with a positive row stride, so a C program and its
 * Lua translation hand GL the same pixels.
 *
 * The rules of require hold: the name is relative, stays inside the
 * folder, and is a regular file, not a link (a submission must not reach
 * another student's work, and a FIFO would block). The file and the
 * pixels are charged to the memory budget, and the pixels' size is read
 * from the PNG's header and refused before anything is decoded, so a
 * small file that decodes huge (a PNG bomb) takes no memory. The file
 * joins the ones a hot reload watches. */
#include "picture_load.h"
#include "scene.h"
#include "sandbox.h"

#include <GL/gl.h>
#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <limits.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static Scene *scene_of(lua_State *L)
{
  return (Scene *)bind_state(L);  /* BindState is Scene's first member */
}

/* A relative path of letters, digits, '_', '-', '.' and '/', with no empty,
 * "." or ".." part. */
static int valid_name(const char *name, size_t len)
{
  if (len == 0 || strlen(name) != len || name[0] == '/' || name[len - 1] == '/') return 0;
  const char *part = name;
  for (const char *p = name;; p++) {
    if (*p == '/' || *p == '\0') {
      size_t n = (size_t)(p - part);
      if (n == 0 || (n == 1 && part[0] == '.') || (n == 2 && part[0] == '.' && part[1] == '.')) return 0;
      if (*p == '\0') return 1;
      part = p + 1;
    } else if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '_' ||
                 *p == '-' || *p == '.')) {
      return 0;
    }
  }
}

/* NULL if path is dir/name itself, a regular file reached through no
 * link; else why not. */
static const char *picture_outside(const char *dir, const char *path, const char *name)
{
  struct stat st;
  if (lstat(path, &st) != 0) return errno == ENOENT ? "does not exist" : "cannot be read";
  if (S_ISLNK(st.st_mode)) return "is a link; pictures are files in the script's folder";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  char real_dir[PATH_MAX], real_path[PATH_MAX];
  if (!realpath(dir, real_dir) || !realpath(path, real_path)) return "cannot be resolved";
  size_t n = strlen(real_dir);
  if (n == 1) n = 0;  /* the folder is / */
  if (strncmp(real_path, real_dir, n) != 0 || real_path[n] != '/' || strcmp(real_path + n + 1, name) != 0)
    return "is reached through a link; pictures are files in the script's folder";
  return NULL;
}

static int new_buffer(lua_State *L)
{
  lua_newuserdatauv(L, (size_t)lua_tointeger(L, 1), 0);
  return 1;
}

static int l_load_image(lua_State *L)
{
  Scene *s = scene_of(L);
  size_t name_len;
  const char *name = luaL_checklstring(L, 1, &name_len);
  if (lua_gettop(L) > 1) return luaL_error(L, "load_image takes 1 argument, got %d", lua_gettop(L));
  if (!valid_name(name, name_len))
    return luaL_argerror(L, 1, "a picture's name is a path inside the script's folder, like \"brick.png\" or "
                               "\"textures/brick.png\" (letters, digits, '_', '-', '.', no \"..\")");
  char path[sizeof s->files[0]];
  if ((size_t)snprintf(path, sizeof path, "%s/%s", s->dir, name) >= sizeof path)
    return luaL_argerror(L, 1, "the picture's path is too long");
  const char *outside = picture_outside(s->dir, path, name);
  if (outside) return luaL_error(L, "load_image '%s': %s %s", name, path, outside);

  /* Watched from here on, whatever happens next: fixing the file reloads. */
  int known = 0;
  for (int i = 0; i < s->nfiles; i++)
    if (strcmp(s->files[i], path) == 0) known = 1;
  if (!known && s->nfiles < MAX_SCENE_FILES) snprintf(s->files[s->nfiles++], sizeof s->files[0], "%s", path);

  int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd >= 0) close(fd);
    return luaL_error(L, "load_image '%s': cannot open %s", name, path);
  }
  size_t left;
  sandbox_charge(L, 0, &left);
  if (st.st_size > PICTURE_MAX_FILE || (size_t)st.st_size > left) {
    close(fd);
    return luaL_error(L, "load_image '%s': the file is %d MiB, more than load_image reads (%d MiB, within the "
                      "memory budget)", name, (int)(st.st_size >> 20), (int)((size_t)PICTURE_MAX_FILE < left
                                                                                ? PICTURE_MAX_FILE >> 20 : (long)(left >> 20)));
  }
  size_t size = (size_t)st.st_size;
  unsigned char *file = lua_newuserdatauv(L, size ? size : 1, 0);
  size_t got = 0;
  while (got < size) {
    ssize_t r = read(fd, file + got, size - got);
    if (r <= 0) break;
    got += (size_t)r;
  }
  close(fd);
  if (got != size) return luaL_error(L, "load_image '%s': cannot read %s", name, path);

  png_image image;
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, file, size))
    return luaL_error(L, "load_image '%s': %s is not a PNG libpng can read (%s)", name, path, image.message);
  /* The header's size, before a byte is decoded. */
  if (image.width > PICTURE_MAX_SIDE || image.height > PICTURE_MAX_SIDE) {
    png_image_free(&image);
    return luaL_error(L, "load_image '%s': the picture is %dx%d, larger than load_image decodes (%dx%d)", name,
                      (int)image.width, (int)image.height, PICTURE_MAX_SIDE, PICTURE_MAX_SIDE);
  }
  image.format = PNG_FORMAT_RGBA;
  size_t stride = PNG_IMAGE_ROW_STRIDE(image), bytes = PNG_IMAGE_BUFFER_SIZE(image, stride);
  sandbox_charge(L, 0, &left);
  if (bytes > left / 2) {  /* the decoded pixels, then the string made of them */
    png_image_free(&image);
    return luaL_error(L, "load_image '%s': the %dx%d picture decodes to %d MiB, more than the memory budget has "
                      "left (%d MiB, of which it takes twice that while loading); use a smaller picture or raise --max-memory",
                      name, (int)image.width, (int)image.height, (int)(bytes >> 20), (int)(left >> 20));
  }
  /* Allocated in a protected call: a memory error must not skip the
   * png_image_free (png_image_finish_read frees the image itself). */
  lua_pushcfunction(L, new_buffer);
  lua_pushinteger(L, (lua_Integer)(bytes ? bytes : 1));
  if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
    png_image_free(&image);
    return lua_error(L);
  }
  unsigned char *px = lua_touserdata(L, -1);
  if (!png_image_finish_read(&image, NULL, px, (png_int_32)stride, NULL))
    return luaL_error(L, "load_image '%s': %s is corrupt or cut short (%s)", name, path, image.message);
  lua_pushlstring(L, (const char *)px, bytes);
  lua_createtable(L, 0, 5);
  lua_insert(L, -2);
  lua_setfield(L, -2, "data");
  lua_pushinteger(L, image.width);
  lua_setfield(L, -2, "width");
  lua_pushinteger(L, image.height);
  lua_setfield(L, -2, "height");
  lua_pushinteger(L, GL_RGBA);
  lua_setfield(L, -2, "format");
  lua_pushinteger(L, GL_UNSIGNED_BYTE);
  lua_setfield(L, -2, "type");
  return 1;
}

void picture_open(lua_State *L)
{
  lua_register(L, "load_image", l_load_image);
}
