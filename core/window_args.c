/* The window's command line: `glsandbox run SCRIPT [options]`. The options
 * and their messages are those of scripts/glsandbox/options.lua, so run
 * reads like render; the help text is scripts/glsandbox/run_help.lua. */
#include "window.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_SIZE 16384

static int usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static int usage(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "glsandbox run: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
  return 2;
}

static int parse_size(const char *text, const char *flag, WindowArgs *a)
{
  char *end;
  errno = 0;
  long w = strtol(text, &end, 10), h = w;
  if (end != text && (*end == 'x' || *end == 'X')) {
    const char *rest = end + 1;
    h = strtol(rest, &end, 10);
    if (end == rest) end = (char *)text;  /* "512x" */
  }
  if (end == text || *end || errno)
    return usage("%s: expected WIDTHxHEIGHT such as 512x512, got '%s'", flag, text);
  if (w < 1 || h < 1 || w > MAX_SIZE || h > MAX_SIZE)
    return usage("%s: %ldx%ld is outside 1x1..%dx%d", flag, w, h, MAX_SIZE, MAX_SIZE);
  a->width = (int)w;
  a->height = (int)h;
  return 0;
}

static int parse_vec3(const char *text, const char *flag, double out[3])
{
  const char *p = text;
  for (int i = 0; i < 3; i++) {
    char *end;
    errno = 0;
    out[i] = strtod(p, &end);
    if (end == p || errno || !isfinite(out[i]) || (i < 2 ? *end != ',' : *end != '\0'))
      return usage("%s: expected X,Y,Z of finite numbers such as 0,2.5,5, got '%s'", flag, text);
    p = end + 1;
  }
  return 0;
}

static int parse_number(const char *text, const char *flag, double lo, double hi, int whole, double *out)
{
  char *end;
  errno = 0;
  double v = strtod(text, &end);
  if (end == text || *end || errno || !(v >= lo && v <= hi) || (whole && v != floor(v))) {
    if (whole) return usage("%s: expected a whole number in %.0f..%.0f, got '%s'", flag, lo, hi, text);
    return usage("%s: expected a number in %g..%g, got '%s'", flag, lo, hi, text);
  }
  *out = v;
  return 0;
}

int window_args_parse(int argc, char **argv, WindowArgs *a)
{
  memset(a, 0, sizeof *a);
  for (int i = 1; i < argc; i++) {
    char flag[64];
    const char *arg = argv[i], *value = NULL;
    if (arg[0] != '-' || strcmp(arg, "-") == 0) {
      if (a->path) return usage("one script at a time: got '%s' and '%s'", a->path, arg);
      a->path = arg;
      continue;
    }
    const char *eq = strchr(arg, '=');
    if (eq && (size_t)(eq - arg) < sizeof flag) {
      snprintf(flag, sizeof flag, "%.*s", (int)(eq - arg), arg);
      value = eq + 1;
    } else {
      snprintf(flag, sizeof flag, "%s", arg);
    }
    if (strcmp(flag, "--help") == 0 || strcmp(flag, "-h") == 0) {
      printf("see 'glsandbox run --help'\n");
      return 0;
    }
    int is_flag = strcmp(flag, "--trusted") == 0 || strcmp(flag, "--polling") == 0 || strcmp(flag, "--timing") == 0 ||
                  strcmp(flag, "--print-overlay") == 0;
    int takes_value = strcmp(flag, "--size") == 0 || strcmp(flag, "--eye") == 0 || strcmp(flag, "--target") == 0 ||
                      strcmp(flag, "--max-instructions") == 0 || strcmp(flag, "--max-memory") == 0 ||
                      strcmp(flag, "--max-seconds") == 0 || strcmp(flag, "--max-surface") == 0;
    if (!is_flag && !takes_value) {
      if (strcmp(flag, "--frames") == 0 || strcmp(flag, "--time") == 0 || strcmp(flag, "--supersample") == 0 ||
          strcmp(flag, "-o") == 0 || strcmp(flag, "--output") == 0)
        return usage("%s is for render and watch; the window runs in real time at the window's own size", flag);
      return usage("unknown option '%s'; see 'glsandbox run --help'", flag);
    }
    if (takes_value && !value) {
      if (i + 1 >= argc) return usage("%s needs a value", flag);
      value = argv[++i];
    }
    double v;
    int r = 0;
    if (strcmp(flag, "--trusted") == 0) a->trusted = 1;
    else if (strcmp(flag, "--polling") == 0) a->polling = 1;
    else if (strcmp(flag, "--timing") == 0) a->timing = 1;
    else if (strcmp(flag, "--print-overlay") == 0) a->print_overlay = 1;
    else if (strcmp(flag, "--size") == 0) r = parse_size(value, flag, a);
    else if (strcmp(flag, "--eye") == 0) r = parse_vec3(value, flag, a->eye), a->has_eye = 1;
    else if (strcmp(flag, "--target") == 0) r = parse_vec3(value, flag, a->target), a->has_target = 1;
    else if (strcmp(flag, "--max-instructions") == 0) {
      if (!(r = parse_number(value, flag, 1000, 1125899906842624.0, 1, &v))) a->budget.max_instructions = (long long)v;
    } else if (strcmp(flag, "--max-memory") == 0) {
      if (!(r = parse_number(value, flag, 1, 65536, 1, &v))) a->budget.max_memory = (size_t)v << 20;
    } else if (strcmp(flag, "--max-seconds") == 0) {
      if (!(r = parse_number(value, flag, 0.001, 86400, 0, &v))) a->budget.max_seconds = v;
    } else if (strcmp(flag, "--max-surface") == 0) {
      if (!(r = parse_number(value, flag, 1, 65536, 1, &v))) a->budget.max_surface = (size_t)v << 20;
    }
    if (r) return r;
  }
  if (!a->path) return usage("give the script to open: glsandbox run SCRIPT");
  struct stat st;
  if (stat(a->path, &st) != 0)
    return usage("%s: %s (check the path; the window opens an existing script)", a->path, strerror(errno));
  if (S_ISDIR(st.st_mode)) return usage("%s is a folder; give the path of a .lua script", a->path);
  return -1;
}
