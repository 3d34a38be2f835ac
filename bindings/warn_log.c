#include "warn_log.h"

#include <stdio.h>
#include <string.h>

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
  const unsigned char *p = data;
  for (size_t i = 0; i < n; i++) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

static uint64_t warning_hash(const char *source, int line, const char *msg)
{
  uint64_t h = 0xcbf29ce484222325ull;
  h = fnv1a(h, source, strlen(source) + 1);
  h = fnv1a(h, &line, sizeof line);
  h = fnv1a(h, msg, strlen(msg));
  return h ? h : 1;  /* 0 marks an empty slot */
}

/* 0: seen before; 1: new, and remembered; 2: new as far as the full table
 * can tell, not remembered. */
static int remember(WarnLog *log, uint64_t h)
{
  size_t i = (size_t)h & (WARN_HASH_SLOTS - 1);
  for (;;) {
    if (log->slots[i] == h) return 0;
    if (log->slots[i] == 0) break;
    i = (i + 1) & (WARN_HASH_SLOTS - 1);
  }
  if (log->used >= WARN_HASH_SLOTS / 4 * 3) {
    log->saturated = 1;
    return 2;
  }
  log->slots[i] = h;
  log->used++;
  return 1;
}

void warn_log_emit(WarnLog *log, WarnSink sink, void *ud, const char *source, int line, const char *msg)
{
  if (!sink) return;
  if (!source) source = "?";
  int fresh = remember(log, warning_hash(source, line, msg));
  if (!fresh) return;
  if (log->shown < WARN_SHOWN) {
    log->shown++;
    sink(ud, source, line, msg);
    return;
  }
  if (log->more == 0 && !log->saturated) snprintf(log->more_source, sizeof log->more_source, "%s", source);
  if (fresh == 1) log->more++;
}

void warn_log_close(WarnLog *log, WarnSink sink, void *ud)
{
  if (sink && log->more > 0) {
    char msg[200];
    snprintf(msg, sizeof msg, "... and %s%ld more warning%s (only the first %d are shown)",
             log->saturated ? "more than " : "", log->more, log->more == 1 && !log->saturated ? "" : "s", WARN_SHOWN);
    sink(ud, log->more_source, 0, msg);
  }
  memset(log, 0, sizeof *log);
}
