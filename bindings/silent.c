#include "silent.h"
#include "texture_warnings.h"
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* {====== once per line
 *
 * registry["glsandbox.silent"]["kind:source:line"] = true: read only when
 * a mistake is seen, so a correct scene never pays for it. */

#define WARNED_KEY "glsandbox.silent"

static int first_time(lua_State *L, const char *kind, const ScriptPos *pos)
{
  if (lua_getfield(L, LUA_REGISTRYINDEX, WARNED_KEY) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, LUA_REGISTRYINDEX, WARNED_KEY);
  }
  lua_pushfstring(L, "%s:%s:%d", kind, pos->source, pos->line);
  int seen = lua_rawget(L, -2) != LUA_TNIL;
  lua_pop(L, 1);
  if (!seen) {
    lua_pushfstring(L, "%s:%s:%d", kind, pos->source, pos->line);
    lua_pushboolean(L, 1);
    lua_rawset(L, -3);
  }
  lua_pop(L, 1);
  return !seen;
}

/* With the call chain that reached the line, as the other draw warnings
 * give it (draws.c). */
static void warn_at(lua_State *L, const char *kind, const ScriptPos *pos, const char *msg)
{
  BindState *B = bind_state(L);
  if (!B->warn || !first_time(L, kind, pos)) return;
  char full[640];
  snprintf(full, sizeof full, "%s", msg);
  call_chain_append(L, full, sizeof full);
  bind_warn_at(B, pos->source, pos->line, full);
}

/* }====== */

/* {====== colours */

static int is_byte(double v)
{
  return v >= 0 && v <= 255 && v == floor(v);
}

void silent_color_warn(lua_State *L, const char *fn, int n, const double *c)
{
  ScriptPos pos;
  caller_line(L, &pos);
  char given[96], clamped[96];
  int bytes = 1;
  size_t g = 0, k = 0;
  for (int i = 0; i < n; i++) {
    double v = c[i], to = v < 0 ? 0 : v > 1 ? 1 : v;
    g += (size_t)snprintf(given + g, sizeof given - g, "%s%.7g", i ? ", " : "", v);
    k += (size_t)snprintf(clamped + k, sizeof clamped - k, "%s%.7g", i ? ", " : "", to);
    if (!is_byte(v)) bytes = 0;
  }
  char msg[400];
  int len = snprintf(msg, sizeof msg, "%s(%s): the float colour calls take components in [0, 1] and GL clamps the "
                     "rest, so this colour is (%s)", fn, given, clamped);
  if (bytes && len > 0 && (size_t)len < sizeof msg)
    snprintf(msg + len, sizeof msg - (size_t)len, "; did you mean glColor%dub(%s), which takes 0 to 255?", n, given);
  warn_at(L, "color", &pos, msg);
}

/* }====== */

/* {====== lighting */

/* The first light enabled, or -1. */
static int first_light_on(void)
{
  GLint lights = 8;
  glGetIntegerv(GL_MAX_LIGHTS, &lights);
  for (GLint i = 0; i < lights && i < 64; i++)
    if (glIsEnabled(GL_LIGHT0 + (GLenum)i)) return (int)i;
  return -1;
}

static void warn_no_normals(lua_State *L, const ScriptPos *pos, int light)
{
  char msg[400];
  snprintf(msg, sizeof msg, "this draw is lit (GL_LIGHTING and GL_LIGHT%d are on) but the script has given no "
           "normal, so every vertex has the default normal (0, 0, 1) and every face is shaded as if it faced +z: "
           "give each face its normal with glNormal3f before its vertices", light);
  warn_at(L, "normals", pos, msg);
}

void silent_draw(lua_State *L, const char *fn, int gives_normals)
{
  BindState *B = bind_state(L);
  B->silent.lit_begin = 0;
  if (!B->in_list) texture_warn_draw(L, fn);
  if (B->in_list || !glIsEnabled(GL_LIGHTING)) return;
  int light = first_light_on();
  if (light >= 0 && (gives_normals || B->silent.normals_given)) return;
  ScriptPos pos;
  caller_line(L, &pos);
  if (light < 0) {
    char msg[400];
    snprintf(msg, sizeof msg, "%s draws with GL_LIGHTING on but no light enabled, so lit faces get only the "
             "ambient light and come out almost black: glEnable(GL_LIGHT0) (and place it with glLightfv), or "
             "glDisable(GL_LIGHTING)", fn);
    warn_at(L, "no light", &pos, msg);
    return;
  }
  if (strcmp(fn, "glBegin") == 0) B->silent.lit_begin = light + 1;  /* its glNormal calls may follow */
  else warn_no_normals(L, &pos, light);
}

void silent_end(lua_State *L)
{
  BindState *B = bind_state(L);
  if (!B->in_list) texture_warn_end(L);
  int light = B->silent.lit_begin - 1;
  B->silent.lit_begin = 0;
  if (light >= 0 && !B->silent.normals_given) warn_no_normals(L, &B->begin_pos, light);
}

/* }====== */

/* {====== materials */

static int faces_overlap(GLenum a, GLenum b)
{
  return a == b || a == GL_FRONT_AND_BACK || b == GL_FRONT_AND_BACK;
}

static int params_overlap(GLenum tracked, GLenum pname)
{
  if (tracked == pname) return 1;
  if (tracked == GL_AMBIENT_AND_DIFFUSE) return pname == GL_AMBIENT || pname == GL_DIFFUSE;
  if (pname == GL_AMBIENT_AND_DIFFUSE) return tracked == GL_AMBIENT || tracked == GL_DIFFUSE;
  return 0;
}

void silent_material(lua_State *L, const char *fn, GLenum face, GLenum pname)
{
  BindState *B = bind_state(L);
  if (B->in_begin || B->in_list || !glIsEnabled(GL_COLOR_MATERIAL)) return;
  GLint tracked_face = GL_FRONT_AND_BACK, tracked = GL_AMBIENT_AND_DIFFUSE;
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, &tracked_face);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &tracked);
  if (!faces_overlap((GLenum)tracked_face, face) || !params_overlap((GLenum)tracked, pname)) return;
  ScriptPos pos;
  caller_line(L, &pos);
  const char *f = enum_name(face, K_FACE), *p = enum_name(pname, K_MATERIAL_PARAM);
  const char *tf = enum_name(tracked_face, K_FACE), *tp = enum_name(tracked, K_COLOR_MATERIAL_MODE);
  char msg[400];
  snprintf(msg, sizeof msg, "%s(%s, %s) has no effect: GL_COLOR_MATERIAL is enabled, so %s of %s follows the current "
           "glColor; glDisable(GL_COLOR_MATERIAL) before setting materials, or give the colour with glColor",
           fn, f ? f : "?", p ? p : "?", tp ? tp : "?", tf ? tf : "?");
  warn_at(L, "material", &pos, msg);
}

/* }====== */
