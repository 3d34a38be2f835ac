#include "c_habits.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* {====== the script as Lua's lexer sees it
 *
 * A copy of the text where the contents of strings are spaces (their
 * quotes kept) and comments are COMMENT bytes, newlines kept: a search for
 * `!=` or `//` in it finds code only, never a string or a Lua comment. */

#define COMMENT '\x02'
#define LINE_MAX_SHOWN 4096

typedef struct {
  const char *text;
  size_t len;
  char *code;
} View;

/* The level of a long bracket at p ("[[", "[==["), or -1. */
static int long_bracket(const char *p, const char *end)
{
  if (p >= end || *p != '[') return -1;
  int level = 0;
  const char *q = p + 1;
  while (q < end && *q == '=') q++, level++;
  return q < end && *q == '[' ? level : -1;
}

/* Where the closing "]==]" of a long bracket's body from p starts, or
 * NULL when the text ends first. */
static const char *long_bracket_close(const char *p, const char *end, int level)
{
  for (; p < end; p++) {
    if (*p != ']') continue;
    const char *q = p + 1;
    int n = 0;
    while (q < end && *q == '=') q++, n++;
    if (n == level && q < end && *q == ']') return p;
  }
  return NULL;
}

static void blank(char *code, const char *text, const char *from, const char *to, char with)
{
  for (const char *p = from; p < to; p++)
    if (*p != '\n') code[p - text] = with;
}

static int view_open(View *v, const char *text, size_t len)
{
  v->text = text;
  v->len = len;
  v->code = malloc(len + 1);
  if (!v->code) return -1;
  memcpy(v->code, text, len);
  v->code[len] = '\0';
  const char *p = text, *end = text + len;
  while (p < end) {
    if (p[0] == '-' && p + 1 < end && p[1] == '-') {
      const char *q = p + 2;
      int level = long_bracket(q, end);
      const char *stop;
      if (level >= 0) {
        const char *close = long_bracket_close(q + level + 2, end, level);
        stop = close ? close + level + 2 : end;
      } else {
        stop = memchr(q, '\n', (size_t)(end - q));
        if (!stop) stop = end;
      }
      blank(v->code, text, p, stop, COMMENT);
      p = stop;
    } else if (*p == '[' && long_bracket(p, end) >= 0) {
      int level = long_bracket(p, end);
      const char *body = p + level + 2;
      const char *close = long_bracket_close(body, end, level);
      blank(v->code, text, body, close ? close : end, ' ');
      p = close ? close + level + 2 : end;
    } else if (*p == '"' || *p == '\'') {
      char quote = *p;
      const char *q = p + 1;
      while (q < end && *q != quote && *q != '\n') q += *q == '\\' && q + 1 < end ? 2 : 1;
      if (q > end) q = end;
      blank(v->code, text, p + 1, q, ' ');
      p = q < end && *q == quote ? q + 1 : q;
    } else {
      p++;
    }
  }
  return 0;
}

static void view_close(View *v)
{
  free(v->code);
  v->code = NULL;
}

/* Line n (1-based) of the code view, NUL-terminated in buf (cut at its
 * size); if raw, of the text itself. Returns its length, or -1 past the end. */
static int line_of(const View *v, int n, int raw, char *buf, size_t size)
{
  const char *src = raw ? v->text : v->code;
  const char *p = src, *end = src + v->len;
  for (int i = 1; i < n; i++) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    if (!nl) return -1;
    p = nl + 1;
  }
  if (n < 1 || (p == end && n > 1 && p[-1] != '\n')) return -1;
  const char *nl = memchr(p, '\n', (size_t)(end - p));
  size_t n_bytes = (size_t)((nl ? nl : end) - p);
  if (n_bytes >= size) n_bytes = size - 1;
  memcpy(buf, p, n_bytes);
  buf[n_bytes] = '\0';
  return (int)n_bytes;
}

static int is_blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == COMMENT;
}

static int has_code(const char *code)
{
  for (; *code; code++)
    if (!is_blank(*code)) return 1;
  return 0;
}

/* Whether [from, to) holds code. */
static int span_has_code(const char *from, const char *to)
{
  for (; from < to; from++)
    if (!is_blank(*from)) return 1;
  return 0;
}

static int is_name_char(char c)
{
  return isalnum((unsigned char)c) || c == '_';
}

static const char *skip_blank(const char *p)
{
  while (*p && is_blank(*p)) p++;
  return p;
}

/* The word at p (letters, digits, '_'), copied into w; returns past it. */
static const char *word_at(const char *p, char *w, size_t size)
{
  size_t n = 0;
  while (is_name_char(p[n])) n++;
  size_t k = n < size - 1 ? n : size - 1;
  memcpy(w, p, k);
  w[k] = '\0';
  return p + n;
}

/* The first occurrence of the word `w` in code, as a whole word. */
static const char *find_word(const char *code, const char *w)
{
  size_t n = strlen(w);
  for (const char *p = strstr(code, w); p; p = strstr(p + 1, w))
    if ((p == code || !is_name_char(p[-1])) && !is_name_char(p[n])) return p;
  return NULL;
}

/* Copies [from, to) trimmed into dst, cut to about 48 bytes with "...". */
static const char *snippet(char *dst, size_t size, const char *from, const char *to)
{
  while (from < to && is_blank(*from)) from++;
  while (to > from && (is_blank(to[-1]))) to--;
  size_t n = (size_t)(to - from), cap = 48;
  if (size - 4 < cap) cap = size - 4;
  size_t o = 0;
  for (size_t i = 0; i < n && o < cap; i++) dst[o++] = from[i] == COMMENT ? ' ' : from[i];
  if (n > cap) memcpy(dst + o, "...", 3), o += 3;
  dst[o] = '\0';
  return dst;
}

/* The expression that ends just before p: a name with its fields and
 * indices (a.b[i].c), scanning back over balanced brackets. */
static const char *lvalue_start(const char *line, const char *p)
{
  while (p > line && is_blank(p[-1])) p--;
  const char *q = p;
  while (q > line) {
    char c = q[-1];
    if (is_name_char(c) || c == '.' || c == ':') {
      q--;
    } else if (c == ']' || c == ')') {
      char open = c == ']' ? '[' : '(';
      int depth = 0;
      while (q > line) {
        q--;
        if (*q == c) depth++;
        else if (*q == open && --depth == 0) break;
      }
      if (depth != 0) return p;
    } else {
      break;
    }
  }
  return q;
}

/* The expression that starts at p: a name with fields, indices and calls. */
static const char *operand_end(const char *p)
{
  p = skip_blank(p);
  while (*p) {
    if (is_name_char(*p) || *p == '.' || *p == ':') {
      p++;
    } else if (*p == '(' || *p == '[') {
      char open = *p, close = *p == '(' ? ')' : ']';
      int depth = 0;
      for (; *p; p++) {
        if (*p == open) depth++;
        else if (*p == close && --depth == 0) break;
      }
      if (*p) p++;
    } else {
      break;
    }
  }
  return p;
}

/* The bracket matching the one at p ('(' or '{'), or NULL. */
static const char *matching(const char *p)
{
  char open = *p, close = open == '(' ? ')' : open == '{' ? '}' : ']';
  int depth = 0;
  for (; *p; p++) {
    if (*p == open) depth++;
    else if (*p == close && --depth == 0) return p;
  }
  return NULL;
}

static int say(char *out, size_t size, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(out, size, fmt, ap);
  va_end(ap);
  return 1;
}

/* }====== */

/* {====== one construct each: `code` is a line's code, the sentence goes to out */

typedef struct {
  const char *op;     /* C's compound assignment */
  const char *lua;    /* Lua's operator */
} Compound;

static const Compound COMPOUNDS[] = {
  {"<<=", "<<"}, {">>=", ">>"}, {"+=", "+"}, {"-=", "-"}, {"*=", "*"}, {"/=", "/"},
  {"%=", "%"}, {"&=", "&"}, {"|=", "|"}, {"^=", "~"}, {NULL, NULL}
};

/* A compound operator at p, not part of ==, <=, >=, ~=. */
static const Compound *compound_at(const char *line, const char *p)
{
  for (const Compound *c = COMPOUNDS; c->op; c++) {
    size_t n = strlen(c->op);
    if (strncmp(p, c->op, n) != 0) continue;
    if (n == 2 && (*p == '<' || *p == '>') && p > line && p[-1] == *p) continue;
    if (p > line && (p[-1] == '=' || p[-1] == '<' || p[-1] == '>' || p[-1] == '~')) continue;
    if (p[n] == '=') continue;
    return c;
  }
  return NULL;
}

/* `x += 1` -> `x = x + 1`; the first compound operator on the line whose
 * first character is `first` (Lua's error token), or any if first is 0. */
static int habit_compound(const char *code, char first, char *out, size_t size)
{
  for (const char *p = code; *p; p++) {
    if (first && *p != first) continue;
    const Compound *c = compound_at(code, p);
    if (!c) continue;
    const char *lhs = lvalue_start(code, p);
    if (!span_has_code(lhs, p)) continue;
    const char *rhs = p + strlen(c->op), *stop = rhs;
    while (*stop && *stop != ';') stop++;
    char l[64], r[64], whole[96];
    snippet(l, sizeof l, lhs, p);
    snippet(r, sizeof r, rhs, stop);
    snippet(whole, sizeof whole, lhs, stop);
    int simple = 1;
    for (const char *q = r; *q; q++)
      if (!is_name_char(*q) && *q != '.' && *q != '"') simple = 0;
    return say(out, size, "`%s` is C; Lua writes `%s = %s %s %s%s%s`", whole, l, l, c->lua,
               simple ? "" : "(", r, simple ? "" : ")");
  }
  return 0;
}

/* `i++` or `++i` -> `i = i + 1`. */
static int habit_increment(const char *code, const char *op, char *out, size_t size)
{
  const char *p = strstr(code, op);
  if (!p) return 0;
  const char *lhs = lvalue_start(code, p);
  char name[64], whole[96];
  if (span_has_code(lhs, p) && !isdigit((unsigned char)*skip_blank(lhs))) {
    snippet(name, sizeof name, lhs, p);
    snippet(whole, sizeof whole, lhs, p + 2);
  } else {
    const char *e = operand_end(p + 2);
    if (e == skip_blank(p + 2)) return 0;
    snippet(name, sizeof name, p + 2, e);
    snippet(whole, sizeof whole, p, e);
  }
  return say(out, size, "`%s` is C; Lua writes `%s = %s %c 1`", whole, name, name, op[0]);
}

static int habit_arrow(const char *code, char *out, size_t size)
{
  const char *p = strstr(code, "->");
  if (!p || !is_name_char(p[2])) return 0;
  const char *lhs = lvalue_start(code, p);
  if (!span_has_code(lhs, p)) return 0;
  char l[64], f[64], whole[96];
  snippet(l, sizeof l, lhs, p);
  const char *e = p + 2;
  while (is_name_char(*e)) e++;
  snippet(f, sizeof f, p + 2, e);
  snippet(whole, sizeof whole, lhs, e);
  return say(out, size, "`%s` is C; Lua writes `%s.%s`", whole, l, f);
}

static int habit_bang(const char *code, char *out, size_t size)
{
  const char *p = strchr(code, '!');
  if (!p) return 0;
  if (p[1] == '=') return say(out, size, "`!=` is C; Lua writes `~=`");
  const char *e = operand_end(p + 1);
  if (e == skip_blank(p + 1)) return say(out, size, "`!` is C; Lua writes `not`");
  char x[64], whole[96];
  snippet(x, sizeof x, p + 1, e);
  snippet(whole, sizeof whole, p, e);
  return say(out, size, "`%s` is C; Lua writes `not %s`", whole, x);
}

static int habit_logic(const char *code, char op, char *out, size_t size)
{
  const char *p = code;
  while ((p = strchr(p, op)) != NULL && p[1] != op && p[1] != '=') p++;
  if (!p) return 0;
  if (p[1] == '=') return habit_compound(code, op, out, size);
  return say(out, size, "`%c%c` is C; Lua writes `%s`", op, op, op == '&' ? "and" : "or");
}

static int habit_c_comment(const char *code, char *out, size_t size)
{
  const char *slashes = strstr(code, "//"), *star = strstr(code, "/*");
  if (star && (!slashes || star < slashes))
    return say(out, size, "`/* */` is C; Lua writes `--[[ ]]` for a comment (or `--` for one line)");
  if (slashes) return say(out, size, "`//` is C; Lua writes `--` for a comment");
  return 0;
}

/* #include, #define and the rest of the preprocessor. */
static int habit_directive(const char *code, char *out, size_t size)
{
  const char *p = skip_blank(code);
  if (*p != '#') return 0;
  char w[32];
  const char *after = word_at(skip_blank(p + 1), w, sizeof w);
  if (strcmp(w, "include") == 0)
    return say(out, size, "`#include` is C: glsandbox provides GL, GLU and GLUT already; delete the line "
               "(a module of your own is `require \"name\"`)");
  if (strcmp(w, "define") == 0) {
    char name[64], value[64];
    const char *v = word_at(skip_blank(after), name, sizeof name);
    if (*v == '(') {
      const char *close = matching(v);
      if (close) {
        char params[64], body[64];
        snippet(params, sizeof params, v + 1, close);
        snippet(body, sizeof body, close + 1, code + strlen(code));
        return say(out, size, "`#define` is C; Lua writes `local function %s(%s) return %s end`", name, params, body);
      }
    }
    snippet(value, sizeof value, v, code + strlen(code));
    if (*name) return say(out, size, "`#define` is C; Lua writes `local %s = %s`", name, *value ? value : "true");
  }
  static const char *const others[] = {"if", "ifdef", "ifndef", "else", "elif", "endif", "undef", "pragma", "error", NULL};
  for (int i = 0; others[i]; i++)
    if (strcmp(w, others[i]) == 0)
      return say(out, size, "`#%s` is C; Lua has no preprocessor: use a `local` or an `if`", w);
  return 0;
}

static int habit_ternary(const char *code, char *out, size_t size)
{
  if (!strchr(code, '?') || !strchr(code, ':')) return 0;
  return say(out, size, "`c ? a : b` is C; Lua writes `c and a or b` (when a is neither false nor nil)");
}

/* A number with C's suffix: 1.0f, 10L, 0x1Fu. */
static int habit_number_suffix(const char *number, char *out, size_t size)
{
  char n[64];
  snprintf(n, sizeof n, "%s", number);
  size_t len = strlen(n);
  int hex = n[0] == '0' && (n[1] == 'x' || n[1] == 'X');
  size_t cut = len;
  while (cut > 0 && strchr(hex ? "uUlL" : "fFuUlL", n[cut - 1])) cut--;
  if (cut == len || cut == 0) return 0;
  char bare[64];
  memcpy(bare, n, cut);
  bare[cut] = '\0';
  char *end;
  strtod(bare, &end);
  if (*end != '\0') return 0;
  return say(out, size, "`%s` is C; Lua writes `%s` (Lua numbers take no suffix)", n, bare);
}

/* C's types, for declarations: `void f() {`, `int x = 3;`, `GLfloat v[4]`. */
static int is_c_type(const char *w)
{
  static const char *const types[] = {
    "void", "int", "float", "double", "char", "bool", "long", "short", "unsigned", "signed", "static",
    "const", "struct", "size_t", "GLfloat", "GLdouble", "GLint", "GLuint", "GLboolean", "GLenum", "GLubyte",
    "GLbyte", "GLshort", "GLushort", "GLsizei", "GLbitfield", "GLclampf", "GLclampd", "GLvoid", NULL
  };
  for (int i = 0; types[i]; i++)
    if (strcmp(w, types[i]) == 0) return 1;
  return 0;
}

/* The names of a C parameter list: "int a, float b" -> "a, b". */
static void parameter_names(const char *from, const char *to, char *dst, size_t size)
{
  size_t o = 0;
  dst[0] = '\0';
  while (from < to) {
    const char *comma = memchr(from, ',', (size_t)(to - from));
    const char *stop = comma ? comma : to;
    const char *e = stop;
    while (e > from && !is_name_char(e[-1])) e--;
    const char *s = e;
    while (s > from && is_name_char(s[-1])) s--;
    char w[48];
    size_t n = (size_t)(e - s) < sizeof w - 1 ? (size_t)(e - s) : sizeof w - 1;
    memcpy(w, s, n);
    w[n] = '\0';
    if (n > 0 && !(strcmp(w, "void") == 0 && !comma && o == 0)) {
      int wrote = snprintf(dst + o, size - o, "%s%s", o ? ", " : "", w);
      if (wrote < 0 || (size_t)wrote >= size - o) return;  /* cut: snprintf ended it */
      o += (size_t)wrote;
    }
    from = comma ? comma + 1 : to;
  }
}

static int habit_declaration(const char *code, char *out, size_t size)
{
  const char *p = skip_blank(code);
  char w[48];
  int types = 0;
  const char *name_at;
  for (;;) {
    const char *after = word_at(p, w, sizeof w);
    if (!*w || !is_c_type(w)) break;
    types++;
    p = skip_blank(after);
    while (*p == '*') p = skip_blank(p + 1);
  }
  if (types == 0 || !is_name_char(*p) || isdigit((unsigned char)*p)) return 0;
  name_at = p;
  char name[64];
  const char *after = word_at(name_at, name, sizeof name);
  const char *q = skip_blank(after);
  if (*q == '(') {
    const char *close = matching(q);
    if (!close) return 0;
    char params[96], whole[96];
    parameter_names(q + 1, close, params, sizeof params);
    snippet(whole, sizeof whole, skip_blank(code), close + 1);
    return say(out, size, "`%s` is C; Lua writes `function %s(%s)` ... `end`", whole, name, params);
  }
  /* `int a = 1, b[2], *c;`: each declarator's name, and its value if any. */
  char names[96] = "", values[96] = "";
  size_t nn = 0, nv = 0;
  int any_value = 0, count = 0;
  const char *d = name_at;
  while (*d && *d != ';') {
    char w2[48];
    d = skip_blank(d);
    while (*d == '*') d = skip_blank(d + 1);
    d = skip_blank(word_at(d, w2, sizeof w2));
    while (*d == '[') {
      const char *close = matching(d);
      d = close ? skip_blank(close + 1) : d + strlen(d);
    }
    const char *value = NULL, *value_end = NULL;
    if (*d == '=') {
      value = d + 1;
      int depth = 0;
      for (; *d && *d != ';' && !(*d == ',' && depth == 0); d++) {
        if (*d == '{' || *d == '(' || *d == '[') depth++;
        else if ((*d == '}' || *d == ')' || *d == ']') && depth > 0) depth--;
      }
      value_end = d;
      any_value = 1;
    }
    static const char nil[] = "nil";
    char v[64];
    snippet(v, sizeof v, value ? value : nil, value ? value_end : nil + 3);
    if (*w2) {
      nn += (size_t)snprintf(names + nn, nn < sizeof names ? sizeof names - nn : 0, "%s%s", count ? ", " : "", w2);
      nv += (size_t)snprintf(values + nv, nv < sizeof values ? sizeof values - nv : 0, "%s%s", count ? ", " : "", v);
      if (nn >= sizeof names || nv >= sizeof values) return 0;
      count++;
    }
    if (*d != ',') break;
    d++;
  }
  if (count == 0) return 0;
  char whole[96];
  snippet(whole, sizeof whole, skip_blank(code), code + strlen(code));
  if (any_value) return say(out, size, "`%s` is C; Lua writes `local %s = %s`", whole, names, values);
  return say(out, size, "`%s` is C; Lua writes `local %s`", whole, names);
}

/* `for (int i = 0; i < 10; i++)`: the Lua loop when the three parts have
 * the usual shapes, else the general form. */
static int habit_for(const char *code, const char *raw, char *out, size_t size)
{
  const char *f = find_word(code, "for");
  if (!f) return 0;
  /* Read from the text itself: the header's own `i--` starts a Lua comment. */
  f = raw + (f - code);
  code = raw;
  const char *open = skip_blank(f + 3);
  if (*open != '(') return 0;
  const char *close = matching(open);
  char whole[96];
  snippet(whole, sizeof whole, f, close ? close + 1 : code + strlen(code));
  char inside[256];
  snippet(inside, sizeof inside, open + 1, close ? close : code + strlen(code));
  char init[80] = "", cond[80] = "", step[80] = "";
  const char *s1 = strchr(inside, ';'), *s2 = s1 ? strchr(s1 + 1, ';') : NULL;
  if (close && s1 && s2) {
    snippet(init, sizeof init, inside, s1);
    snippet(cond, sizeof cond, s1 + 1, s2);
    snippet(step, sizeof step, s2 + 1, inside + strlen(inside));
  }
  /* init: [type] i = a */
  char var[48] = "", type[48], first[48] = "", last[64] = "", by[64] = "";
  const char *p = init;
  for (;;) {
    const char *after = word_at(p, type, sizeof type);
    if (!is_c_type(type)) break;
    p = skip_blank(after);
  }
  p = skip_blank(word_at(p, var, sizeof var));
  if (*p == '=') snippet(first, sizeof first, p + 1, p + strlen(p));
  /* step: i++, ++i, i--, --i, i += k, i -= k */
  int dir = 0;
  char k[48] = "1";
  if (*var) {
    size_t n = strlen(var);
    char plus[64], minus[64], pre_plus[64], pre_minus[64];
    snprintf(plus, sizeof plus, "%s++", var);
    snprintf(minus, sizeof minus, "%s--", var);
    snprintf(pre_plus, sizeof pre_plus, "++%s", var);
    snprintf(pre_minus, sizeof pre_minus, "--%s", var);
    if (strcmp(step, plus) == 0 || strcmp(step, pre_plus) == 0) dir = 1;
    else if (strcmp(step, minus) == 0 || strcmp(step, pre_minus) == 0) dir = -1;
    else if (strncmp(step, var, n) == 0) {
      const char *q = skip_blank(step + n);
      if ((q[0] == '+' || q[0] == '-') && q[1] == '=') {
        dir = q[0] == '+' ? 1 : -1;
        snippet(k, sizeof k, q + 2, q + strlen(q));
      }
    }
  }
  /* cond: i < b, i <= b, i > b, i >= b, i != b */
  if (dir && *first && strncmp(cond, var, strlen(var)) == 0) {
    const char *q = skip_blank(cond + strlen(var));
    char op[3] = {q[0], q[1] == '=' ? '=' : '\0', '\0'};
    const char *b = skip_blank(q + strlen(op));
    char *end;
    long bound = strtol(b, &end, 10);
    int literal = *b && *skip_blank(end) == '\0';
    int unit = strcmp(k, "1") == 0;
    if (strcmp(op, "<=") == 0 || strcmp(op, ">=") == 0) {
      snprintf(last, sizeof last, "%s", b);
    } else if ((strcmp(op, "<") == 0 || (strcmp(op, "!=") == 0 && dir > 0)) && unit) {
      if (literal) snprintf(last, sizeof last, "%ld", bound - 1);
      else snprintf(last, sizeof last, "%s - 1", b);
    } else if ((strcmp(op, ">") == 0 || (strcmp(op, "!=") == 0 && dir < 0)) && unit) {
      if (literal) snprintf(last, sizeof last, "%ld", bound + 1);
      else snprintf(last, sizeof last, "%s + 1", b);
    }
    if (strcmp(op, "<") != 0 && strcmp(op, "<=") != 0 && strcmp(op, ">") != 0 && strcmp(op, ">=") != 0 &&
        strcmp(op, "!=") != 0)
      last[0] = '\0';
    if ((dir > 0) != (op[0] == '<' || op[0] == '!')) last[0] = '\0';
    if (dir < 0 || !unit) snprintf(by, sizeof by, ", %s%s", dir < 0 ? "-" : "", k);
  }
  if (*last)
    return say(out, size, "`%s` is C; Lua writes `for %s = %s, %s%s do` ... `end`", whole, var, first, last, by);
  return say(out, size, "`%s` is C; Lua writes `for i = first, last do` ... `end` (or `while cond do` ... `end`)",
             whole);
}

/* Whether the code at p starts a statement (`return`, `y = 1`, `f()`)
 * rather than going on with an expression (`and c`, `== 1`, `.. s`). */
static int starts_statement(const char *p)
{
  char w[16];
  word_at(p, w, sizeof w);
  if (!*w || isdigit((unsigned char)*w)) return 0;
  static const char *const ops[] = {"and", "or", "then", "do", NULL};
  for (int i = 0; ops[i]; i++)
    if (strcmp(w, ops[i]) == 0) return 0;
  return 1;
}

/* `if (x) {`, `} else if (x) {` and `while (x) {`: keyword is "if" or "while". */
static int habit_header(const char *code, const char *keyword, char *out, size_t size)
{
  const char *k = find_word(code, keyword);
  if (!k) return 0;
  const char *e = strcmp(keyword, "if") == 0 ? find_word(code, "else") : NULL;
  int elseif = e && e < k && skip_blank(e + 4) == k;
  const char *c = skip_blank(k + strlen(keyword));
  char cond[64], whole[96];
  const char *stop;
  const char *close = *c == '(' ? matching(c) : NULL;
  const char *rest = close ? skip_blank(close + 1) : NULL;
  if (close && (!has_code(rest) || *rest == '{' || starts_statement(rest))) {
    /* `if (x) {`, `if (x) return;` or `if (x)` alone: the parentheses are C's */
    snippet(cond, sizeof cond, c + 1, close);
    stop = *rest == '{' ? rest + 1 : close + 1;
  } else {
    const char *brace = strrchr(c, '{');
    if (!brace || has_code(brace + 1)) return 0;
    snippet(cond, sizeof cond, c, brace);
    stop = brace + 1;
  }
  snippet(whole, sizeof whole, elseif ? e : k, stop);
  const char *start = elseif ? "elseif" : keyword, *then = strcmp(keyword, "while") == 0 ? "do" : "then";
  return say(out, size, "`%s` is C; Lua writes `%s %s %s` ... `end`", whole, start, cond, then);
}

/* A line that opens or closes a C block with a brace. */
static int habit_brace(const char *code, char brace, char *out, size_t size)
{
  const char *p = strchr(code, brace);
  if (!p) return 0;
  if (brace == '}') {
    const char *s = skip_blank(code);
    if (s != p) return 0;
    const char *e = find_word(p, "else");
    if (e && skip_blank(p + 1) == e) return say(out, size, "`} else {` is C; Lua writes `else`");
    return say(out, size, "`}` is C; Lua writes `end`");
  }
  if (has_code(p + 1)) return 0;
  const char *e = find_word(code, "else");
  if (e && skip_blank(e + 4) == p) return say(out, size, "`else {` is C; Lua writes `else`");
  const char *fn = find_word(code, "function");
  const char *before = p;
  while (before > code && is_blank(before[-1])) before--;
  if (fn && before > code && before[-1] == ')') {
    char head[96];
    snippet(head, sizeof head, fn, before);
    return say(out, size, "`%s {` is C; Lua writes `%s` ... `end`", head, head);
  }
  const char *d = find_word(code, "do");
  if (d && skip_blank(d + 2) == p) return say(out, size, "`do {` is C; Lua writes `repeat` ... `until not (cond)`");
  /* A brace after `)` opens a block; after `=` or `(` it is a Lua table,
   * and alone on its line it may be either. */
  if (before > code && before[-1] == ')')
    return say(out, size, "`{` opening a block is C; Lua writes `then`, `do` or nothing, and `end` to close it");
  return 0;
}

/* `i--` on the line before: in Lua `--` starts a comment, so the statement
 * is a bare name and Lua's error is at the next token. */
static int habit_decrement(const char *code, const char *raw, char *out, size_t size)
{
  const char *comment = strchr(code, COMMENT);
  if (!comment || strncmp(raw + (comment - code), "--", 2) != 0) return 0;
  const char *start = skip_blank(code);
  if (start >= comment || is_blank(comment[-1])) return 0;
  for (const char *q = start; q < comment; q++)
    if (!is_name_char(*q) && *q != '.' && *q != '[' && *q != ']') return 0;
  char name[64];
  snippet(name, sizeof name, start, comment);
  return say(out, size, "`%s--` is C; Lua writes `%s = %s - 1` (in Lua `--` starts a comment)", name, name, name);
}

/* }====== */

/* {====== Lua's syntax errors */

/* The token Lua names: "... near '!'" -> "!", "near <eof>" -> "<eof>". */
static void near_token(const char *words, char *tok, size_t size)
{
  tok[0] = '\0';
  const char *p = strstr(words, " near ");
  if (!p) return;
  p += 6;
  if (*p == '\'') {
    const char *q = strrchr(p + 1, '\'');
    if (!q) q = p + strlen(p);
    size_t n = (size_t)(q - p - 1) < size - 1 ? (size_t)(q - p - 1) : size - 1;
    memcpy(tok, p + 1, n);
    tok[n] = '\0';
  } else {
    snprintf(tok, size, "%s", p);
  }
}

/* The nearest line above n with code, or 0. */
static int previous_code_line(const View *v, int n, char *buf, size_t size)
{
  for (int k = n - 1; k >= 1; k--) {
    if (line_of(v, k, 0, buf, size) < 0) return 0;
    if (has_code(buf)) return k;
  }
  return 0;
}

/* Whether the first code on line n is Lua's token (so the statement that
 * went wrong may have started on an earlier line). */
static int token_starts_line(const char *code, const char *tok)
{
  const char *p = skip_blank(code);
  return *tok && strncmp(p, tok, strlen(tok)) == 0;
}

/* The constructs Lua's error token points at on its own line. */
static int habit_at_token(const char *code, const char *raw, const char *tok, const char *words, char *out,
                          size_t size)
{
  if (strncmp(words, "malformed number near", 21) == 0) return habit_number_suffix(tok, out, size);
  if (strcmp(tok, "!") == 0) return habit_bang(code, out, size);
  if (strcmp(tok, "&") == 0) return habit_logic(code, '&', out, size);
  if (strcmp(tok, "|") == 0) return habit_logic(code, '|', out, size);
  if (strcmp(tok, "+") == 0) {
    const char *inc = strstr(code, "++"), *cmp = strstr(code, "+=");
    if (inc && (!cmp || inc < cmp)) return habit_increment(code, "++", out, size);
    return habit_compound(code, '+', out, size);
  }
  if (strcmp(tok, "-") == 0 || strcmp(tok, ">") == 0) {
    const char *arrow = strstr(code, "->");
    if (arrow && is_name_char(arrow[2]) && habit_arrow(code, out, size)) return 1;
    return habit_compound(code, tok[0], out, size);
  }
  if (strcmp(tok, "*") == 0 || strcmp(tok, "/") == 0) {
    const char *star = strstr(code, "/*");
    const char *compound = NULL;
    for (const char *p = code; *p && !compound; p++)
      if (*p == tok[0] && compound_at(code, p)) compound = p;
    if (star && (!compound || star < compound)) return habit_c_comment(code, out, size);
    if (compound) return habit_compound(code, tok[0], out, size);
    return tok[0] == '*' && habit_declaration(code, out, size);
  }
  if (strcmp(tok, "//") == 0) return habit_c_comment(code, out, size);
  if (strcmp(tok, "%") == 0 || strcmp(tok, "^") == 0 || strcmp(tok, "<") == 0)
    return habit_compound(code, tok[0], out, size);
  if (strcmp(tok, "#") == 0) return habit_directive(code, out, size);
  if (strcmp(tok, "?") == 0) return habit_ternary(code, out, size);
  if (strcmp(tok, "(") == 0 && strstr(words, "<name> expected")) return habit_for(code, raw, out, size);
  if (strcmp(tok, "{") == 0 || strcmp(tok, "}") == 0) return habit_brace(code, tok[0], out, size);
  if (is_name_char(tok[0]) || strcmp(tok, "*") == 0) return habit_declaration(code, out, size);
  return 0;
}

/* A C `if`/`while` header up to 30 lines above the error that Lua read as
 * a call: Lua says "'then' expected" at whatever comes after its braces. */
static int habit_header_above(const View *v, int line, const char *tok, const char *keyword, char *out, size_t size,
                              int *found)
{
  char code[LINE_MAX_SHOWN];
  const char *lua_word = strcmp(keyword, "while") == 0 ? "do" : "then";
  for (int k = line; k >= 1 && k > line - 30; k--) {
    if (line_of(v, k, 0, code, sizeof code) < 0) continue;
    const char *at = find_word(code, keyword);
    if (!at) continue;
    /* On Lua's line, a header after its token is one Lua has not read yet. */
    const char *t = k == line && is_name_char(*tok) ? find_word(code, tok) : NULL;
    if (t && t < at) continue;
    if (find_word(code, lua_word)) return 0;
    *found = k;
    return habit_header(code, keyword, out, size);
  }
  return 0;
}

/* "'}' expected (to close '{' at line 5) near ...": the brace that opened
 * a C block was read as a table. */
static int habit_opened_at(const View *v, const char *words, char *out, size_t size, int *found)
{
  const char *p = strstr(words, "(to close '{' at line ");
  if (!p) return 0;
  int k = atoi(p + 22);
  char code[LINE_MAX_SHOWN], raw[LINE_MAX_SHOWN];
  if (k < 1 || line_of(v, k, 0, code, sizeof code) < 0) return 0;
  /* A brace alone on its line: the header, if any, is the line above. */
  if (*skip_blank(code) == '{' && !has_code(skip_blank(code) + 1)) {
    k = previous_code_line(v, k, code, sizeof code);
    if (k < 1) return 0;
    if (!find_word(code, "for") && !find_word(code, "if") && !find_word(code, "while") &&
        !habit_declaration(code, out, size))
      return 0;
  }
  if (line_of(v, k, 1, raw, sizeof raw) < 0) return 0;
  *found = k;
  if (find_word(code, "for")) return habit_for(code, raw, out, size);
  if (find_word(code, "if")) return habit_header(code, "if", out, size);
  if (find_word(code, "while")) return habit_header(code, "while", out, size);
  if (habit_declaration(code, out, size)) return 1;
  return habit_brace(code, '{', out, size);
}

int c_habit_syntax(const char *text, size_t len, int line, const char *words, char *out, size_t size)
{
  if (!text || line < 1 || !words) return 0;
  View v;
  if (view_open(&v, text, len) != 0) return 0;
  char code[LINE_MAX_SHOWN], prev[LINE_MAX_SHOWN], raw[LINE_MAX_SHOWN], tok[64], sentence[400];
  int where = line, ok = 0;
  near_token(words, tok, sizeof tok);
  int have_line = line_of(&v, line, 0, code, sizeof code) >= 0;
  if (!have_line) code[0] = '\0';
  if (have_line && line_of(&v, line, 1, raw, sizeof raw) >= 0)
    ok = habit_at_token(code, raw, tok, words, sentence, sizeof sentence);
  if (!ok && strstr(words, "'then' expected")) ok = habit_header_above(&v, line, tok, "if", sentence, sizeof sentence, &where);
  if (!ok && strstr(words, "'do' expected")) {
    ok = habit_header_above(&v, line, tok, "while", sentence, sizeof sentence, &where);
    if (!ok) ok = habit_header_above(&v, line, tok, "for", sentence, sizeof sentence, &where);
  }
  if (!ok) ok = habit_opened_at(&v, words, sentence, sizeof sentence, &where);
  /* The statement that went wrong began on an earlier line when Lua's
   * token is the first of its line (or the end of the text). */
  if (!ok && (strcmp(tok, "<eof>") == 0 || token_starts_line(code, tok) || !has_code(code))) {
    int k = previous_code_line(&v, strcmp(tok, "<eof>") == 0 && !has_code(code) ? line + 1 : line, prev, sizeof prev);
    if (k > 0 && line_of(&v, k, 1, raw, sizeof raw) >= 0) {
      where = k;
      ok = habit_decrement(prev, raw, sentence, sizeof sentence);
      if (!ok) ok = habit_c_comment(prev, sentence, sizeof sentence);
    }
  }
  if (!ok && have_line) {
    where = line;
    ok = habit_c_comment(code, sentence, sizeof sentence);
  }
  view_close(&v);
  if (!ok) return 0;
  if (where != line) snprintf(out, size, "on line %d, %s", where, sentence);
  else snprintf(out, size, "%s", sentence);
  return 1;
}

/* }====== */

/* {====== run-time errors */

/* The name in "(global 'name')", or "". */
static void global_in(const char *words, char *name, size_t size)
{
  name[0] = '\0';
  const char *p = strstr(words, "(global '");
  if (!p) return;
  p += 9;
  const char *q = strchr(p, '\'');
  if (!q || (size_t)(q - p) >= size) return;
  memcpy(name, p, (size_t)(q - p));
  name[q - p] = '\0';
}

int c_habit_runtime(const char *text, size_t len, int line, const char *words, int null_defined,
                    char *out, size_t size)
{
  if (!words) return 0;
  char name[64];
  global_in(words, name, sizeof name);
  if (strstr(words, "attempt to call a nil value")) {
    if (strcmp(name, "printf") == 0)
      return say(out, size, "`printf` is C; Lua writes `print(string.format(\"%%d\", x))`, or `print(x)`");
    if (strcmp(name, "sprintf") == 0) return say(out, size, "`sprintf` is C; Lua writes `string.format(...)`");
    if (strcmp(name, "puts") == 0) return say(out, size, "`puts` is C; Lua writes `print(...)`");
  }
  if (strcmp(name, "NULL") == 0 && !null_defined) return say(out, size, "`NULL` is C; Lua writes `nil`");
  if (!text || line < 1) return 0;
  View v;
  if (view_open(&v, text, len) != 0) return 0;
  char code[LINE_MAX_SHOWN];
  int ok = 0;
  if (line_of(&v, line, 0, code, sizeof code) >= 0) {
    /* `x = 1.5 // cells`: floor division by a nil global named right
     * after the `//`. */
    if (*name && strstr(words, "arithmetic on a nil value")) {
      for (const char *p = strstr(code, "//"); p && !ok; p = strstr(p + 2, "//")) {
        char w[64];
        word_at(skip_blank(p + 2), w, sizeof w);
        if (strcmp(w, name) == 0) {
          char comment[64];
          snippet(comment, sizeof comment, p + 2, code + strlen(code));
          ok = say(out, size, "`// %s` is C; Lua writes `-- %s` for a comment (in Lua `//` is floor division)",
                   comment, comment);
        }
      }
    }
    if (!ok && !null_defined && find_word(code, "NULL")) ok = say(out, size, "`NULL` is C; Lua writes `nil`");
  }
  view_close(&v);
  return ok;
}

/* }====== */

/* {====== valid Lua with a C meaning */

static int is_keyword(const char *w)
{
  static const char *const keywords[] = {"and", "break", "do", "else", "elseif", "end", "false", "for", "function",
                                         "goto", "if", "in", "local", "nil", "not", "or", "repeat", "return",
                                         "then", "true", "until", "while", NULL};
  for (int i = 0; keywords[i]; i++)
    if (strcmp(w, keywords[i]) == 0) return 1;
  return 0;
}

/* `x = i--;`: a name right before a comment that holds only ';'. */
static int lint_decrement(const char *code, const char *raw, char *out, size_t size)
{
  const char *comment = strchr(code, COMMENT);
  if (!comment || comment == code || !is_name_char(comment[-1])) return 0;
  const char *body = raw + (comment - code);
  if (strncmp(body, "--", 2) != 0) return 0;
  body += 2;
  if (*body != ';') {
    for (const char *q = body; *q; q++)
      if (!is_blank(*q)) return 0;
  }
  const char *s = comment;
  while (s > code && is_name_char(s[-1])) s--;
  char name[64];
  snippet(name, sizeof name, s, comment);
  if (is_keyword(name) || isdigit((unsigned char)name[0])) return 0;
  return say(out, size, "`%s--` is C; Lua writes `%s = %s - 1` (in Lua `--` starts a comment, so nothing is "
             "decremented here)", name, name, name);
}

/* The calls that return GL booleans, Lua's true and false here: glIsEnabled,
 * glIsList, ... and glGetBooleanv of one value. */
static int returns_boolean(const char *p)
{
  char w[48];
  const char *after = word_at(p, w, sizeof w);
  if (*skip_blank(after) != '(') return 0;
  return (strncmp(w, "glIs", 4) == 0 && isupper((unsigned char)w[4])) || strcmp(w, "glGetBooleanv") == 0;
}

/* `glIsEnabled(x) == 1`: GL's booleans are Lua's true and false here,
 * and true == 1 is false. */
static int lint_boolean_compare(const char *code, char *out, size_t size)
{
  for (const char *p = strstr(code, "gl"); p; p = strstr(p + 2, "gl")) {
    if ((p > code && is_name_char(p[-1])) || !returns_boolean(p)) continue;
    const char *e = operand_end(p);
    const char *op = skip_blank(e);
    const char *num = NULL, *left = p;
    if ((op[0] == '=' || op[0] == '~') && op[1] == '=') {
      num = skip_blank(op + 2);
      if (!isdigit((unsigned char)*num)) num = NULL;
    }
    if (!num) {
      /* 1 == glIsEnabled(x) */
      const char *b = p;
      while (b > code && is_blank(b[-1])) b--;
      if (b - code >= 2 && b[-1] == '=' && (b[-2] == '=' || b[-2] == '~')) {
        const char *d = b - 2;
        while (d > code && is_blank(d[-1])) d--;
        const char *s = d;
        while (s > code && (isdigit((unsigned char)s[-1]) || s[-1] == '.')) s--;
        if (s < d && (s == code || !is_name_char(s[-1]))) {
          num = s;
          left = s;
          e = operand_end(p);
        }
      }
    }
    if (!num) continue;
    char call[64], whole[96], fn[32];
    snippet(call, sizeof call, p, operand_end(p));
    word_at(p, fn, sizeof fn);
    const char *stop = left == p ? num : e;
    while (isdigit((unsigned char)*stop) || *stop == '.') stop++;
    if (left != p) stop = e;
    snippet(whole, sizeof whole, left, stop);
    return say(out, size, "`%s` is C; Lua writes `%s` or `not %s` (%s returns true or false here, and in Lua "
               "true == 1 is false)", whole, call, call, fn);
  }
  return 0;
}

void c_habit_lint(const char *text, size_t len, CHabitFound found, void *ud)
{
  if (!text || !found) return;
  char code[LINE_MAX_SHOWN], raw[LINE_MAX_SHOWN], sentence[400];
  /* Lua skips a first line that starts with '#' (for #!/usr/bin/env lua),
   * so an #include there is no error, and a #define defines nothing. */
  size_t at = 0;
  if (len > 1 && text[0] == '#' && text[1] != '!') {
    const char *nl = memchr(text, '\n', len);
    size_t k = nl ? (size_t)(nl - text) : len;
    if (k >= sizeof code) k = sizeof code - 1;
    memcpy(code, text, k);
    code[k] = '\0';
    if (habit_directive(code, sentence, sizeof sentence)) found(ud, 1, sentence);
    at = nl ? k + 1 : len + 1;
  }
  View v;
  if (view_open(&v, text, len) != 0) return;
  for (int n = at ? 2 : 1; at <= len; n++) {
    const char *nl = memchr(text + at, '\n', len - at);
    size_t stop = nl ? (size_t)(nl - text) : len, k = stop - at;
    if (k >= sizeof code) k = sizeof code - 1;
    memcpy(code, v.code + at, k);
    memcpy(raw, text + at, k);
    code[k] = raw[k] = '\0';
    if (lint_decrement(code, raw, sentence, sizeof sentence) || lint_boolean_compare(code, sentence, sizeof sentence))
      found(ud, n, sentence);
    if (!nl) break;
    at = stop + 1;
  }
  view_close(&v);
}

/* }====== */
