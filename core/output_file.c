#include "output_file.h"

#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* As the kernel allows (MAXSYMLINKS); past it the chain is a loop. */
#define MAX_LINK_HOPS 40

static int fail(OutputFile *o, int code, char *err, size_t errlen)
{
  snprintf(err, errlen, "cannot write %s: %s", o->shown, strerror(code));
  return -1;
}

/* The folder part of path with its trailing slash ("" for a bare name). */
static size_t folder_length(const char *path)
{
  const char *slash = strrchr(path, '/');
  return slash ? (size_t)(slash - path) + 1 : 0;
}

/* Follows path through its chain of symbolic links to the path that is
 * finally written: out gets it, *st its lstat, *exists whether it exists.
 * A dangling link gives its missing target, which is then created. */
static int follow_links(const char *path, char *out, size_t n, struct stat *st, int *exists)
{
  if (snprintf(out, n, "%s", path) >= (int)n) {
    errno = ENAMETOOLONG;
    return -1;
  }
  for (int hops = 0; hops <= MAX_LINK_HOPS; hops++) {
    if (lstat(out, st) != 0) {
      if (errno != ENOENT) return -1;
      *exists = 0;
      return 0;
    }
    if (!S_ISLNK(st->st_mode)) {
      *exists = 1;
      return 0;
    }
    char link[4096];
    ssize_t len = readlink(out, link, sizeof link - 1);
    if (len < 0) return -1;
    link[len] = '\0';
    if (link[0] == '/') {
      if (snprintf(out, n, "%s", link) >= (int)n) {
        errno = ENAMETOOLONG;
        return -1;
      }
    } else {
      /* A relative target is relative to the link's own folder. */
      size_t keep = folder_length(out);
      if (keep + (size_t)len + 1 > n) {
        errno = ENAMETOOLONG;
        return -1;
      }
      memcpy(out + keep, link, (size_t)len + 1);
    }
  }
  errno = ELOOP;
  return -1;
}

static mode_t current_umask(void)
{
  /* The only way to read the umask is to set it; nothing else in the
   * process creates files between the two calls. */
  mode_t mask = umask(022);
  umask(mask);
  return mask;
}

static int open_written_through(OutputFile *o, const char *target, char *err, size_t errlen)
{
  /* No O_CREAT and no O_TRUNC: the node exists and is not a regular file;
   * a FIFO's open waits for its reader, as a shell redirection does. */
  int fd = open(target, O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return fail(o, errno, err, errlen);
  o->stream = fdopen(fd, "wb");
  if (!o->stream) {
    int code = errno;
    close(fd);
    return fail(o, code, err, errlen);
  }
  return 0;
}

static int open_replaced(OutputFile *o, const char *target, const struct stat *st, int exists,
                         char *err, size_t errlen)
{
  size_t keep = folder_length(target);
  /* Hidden, so a folder listing or a glob for *.png never picks it up. */
  int n = snprintf(o->temp_path, sizeof o->temp_path, "%.*s.%s.XXXXXX", (int)keep, target, target + keep);
  if (n < 0 || (size_t)n >= sizeof o->temp_path ||
      snprintf(o->final_path, sizeof o->final_path, "%s", target) >= (int)sizeof o->final_path) {
    o->temp_path[0] = o->final_path[0] = '\0';
    return fail(o, ENAMETOOLONG, err, errlen);
  }
  int fd = mkstemp(o->temp_path);
  if (fd < 0) {
    int code = errno;
    o->temp_path[0] = o->final_path[0] = '\0';
    return fail(o, code, err, errlen);
  }
  /* mkstemp makes the file 0600; the result gets the old file's mode, or
   * what a plain create would give. */
  mode_t mode = exists ? (st->st_mode & 07777) : (0666 & ~current_umask());
  if (fchmod(fd, mode) != 0 || !(o->stream = fdopen(fd, "wb"))) {
    int code = errno;
    close(fd);
    unlink(o->temp_path);
    o->temp_path[0] = o->final_path[0] = '\0';
    return fail(o, code, err, errlen);
  }
  return 0;
}

int output_file_open(OutputFile *o, const char *path, char *err, size_t errlen)
{
  memset(o, 0, sizeof *o);
  snprintf(o->shown, sizeof o->shown, "%s", path);
  if (strcmp(path, OUTPUT_STDOUT) == 0) {
    o->stream = stdout;
    o->is_stdout = 1;
    return 0;
  }
  if (path[0] == '\0') {
    snprintf(err, errlen, "cannot write to an empty path: give a file name");
    return -1;
  }
  char target[4096];
  struct stat st;
  int exists = 0;
  if (follow_links(path, target, sizeof target, &st, &exists) != 0) return fail(o, errno, err, errlen);
  if (exists && S_ISDIR(st.st_mode)) return fail(o, EISDIR, err, errlen);
  if (exists && !S_ISREG(st.st_mode)) return open_written_through(o, target, err, errlen);
  return open_replaced(o, target, &st, exists, err, errlen);
}

int output_file_write(OutputFile *o, const void *data, size_t len)
{
  if (o->failed_errno) return -1;
  errno = 0;
  if (len > 0 && fwrite(data, 1, len, o->stream) != len) {
    o->failed_errno = errno ? errno : EIO;
    return -1;
  }
  return 0;
}

int output_file_commit(OutputFile *o, char *err, size_t errlen)
{
  int code = o->failed_errno;
  errno = 0;
  if (fflush(o->stream) != 0 && !code) code = errno ? errno : EIO;
  if (o->is_stdout) {
    if (ferror(stdout) && !code) code = EIO;
    clearerr(stdout);
  } else {
    /* No fsync: watch writes a PNG on every save and the rename already
     * keeps readers from half a file; surviving a power cut is not a goal. */
    if (fclose(o->stream) != 0 && !code) code = errno ? errno : EIO;
  }
  o->stream = NULL;
  if (!code && o->temp_path[0] && rename(o->temp_path, o->final_path) != 0) code = errno;
  if (code) {
    if (o->temp_path[0]) unlink(o->temp_path);
    return fail(o, code, err, errlen);
  }
  return 0;
}

/* Flushes and closes the stream once, for the commits. Returns the first
 * error seen, or 0. */
static int finish_stream(OutputFile *o)
{
  int code = o->failed_errno;
  if (!o->stream) return code;
  errno = 0;
  if (fflush(o->stream) != 0 && !code) code = errno ? errno : EIO;
  if (fclose(o->stream) != 0 && !code) code = errno ? errno : EIO;
  o->stream = NULL;
  o->failed_errno = code;
  return code;
}

int output_file_commit_new(OutputFile *o, const char *path, char *err, size_t errlen)
{
  snprintf(o->shown, sizeof o->shown, "%s", path);
  if (o->is_stdout || !o->temp_path[0]) return fail(o, EINVAL, err, errlen);
  int code = finish_stream(o);
  if (!code) {
    if (link(o->temp_path, path) == 0) {
      unlink(o->temp_path);
      o->temp_path[0] = '\0';
      return 0;
    }
    code = errno;
    if (code == EEXIST) return 1;
    /* A file system without hard links (FAT, some network mounts): the
     * check and the rename are two steps there, the best it allows. */
    if (code == EPERM || code == EOPNOTSUPP) {
      struct stat st;
      if (lstat(path, &st) == 0) return 1;
      code = rename(o->temp_path, path) == 0 ? 0 : errno;
      if (!code) {
        o->temp_path[0] = '\0';
        return 0;
      }
    }
  }
  unlink(o->temp_path);
  o->temp_path[0] = '\0';
  return fail(o, code, err, errlen);
}

void output_file_discard(OutputFile *o)
{
  if (o->stream && !o->is_stdout) fclose(o->stream);
  else if (o->stream) fflush(o->stream);
  o->stream = NULL;
  if (o->temp_path[0]) unlink(o->temp_path);
}

int output_file_save(const char *path, const void *data, size_t len, char *err, size_t errlen)
{
  OutputFile o;
  if (output_file_open(&o, path, err, errlen) != 0) return -1;
  output_file_write(&o, data, len);
  return output_file_commit(&o, err, errlen);
}

static int l_write_file(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  size_t len;
  const char *text = luaL_checklstring(L, 2, &len);
  char err[1400];
  if (output_file_save(path, text, len, err, sizeof err) != 0) {
    lua_pushnil(L);
    lua_pushstring(L, err);
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

void output_file_lua_open(lua_State *L)
{
  lua_pushcfunction(L, l_write_file);
  lua_setfield(L, -2, "write_file");
}
