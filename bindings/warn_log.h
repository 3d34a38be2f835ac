/* A scene's teaching warnings on their way to the caller's sink: each
 * (file, line, text) once, and at most WARN_SHOWN of them, with a closing
 * count of the rest. A script can make a warning per call (glCallList(n)
 * of a list never compiled names n), and each would otherwise reach the
 * grader's results.json. The log is fixed in size, so it needs no memory
 * beyond the BindState it lives in. */
#ifndef GLSANDBOX_WARN_LOG_H
#define GLSANDBOX_WARN_LOG_H

#include <stdint.h>

#define WARN_SHOWN 100
/* Hashes of the warnings seen, shown or not, so the closing count counts
 * each once; a power of two, kept at most three quarters full. */
#define WARN_HASH_SLOTS 4096

typedef void (*WarnSink)(void *ud, const char *source, int line, const char *msg);

typedef struct {
  uint64_t slots[WARN_HASH_SLOTS];  /* 0: empty */
  int used;
  int shown;
  long more;                        /* distinct warnings past WARN_SHOWN, remembered */
  int saturated;                    /* the table filled: there were more than `more` */
  char more_source[256];            /* where the first of them was */
} WarnLog;

/* Passes the warning to sink unless it was seen or WARN_SHOWN were shown. */
void warn_log_emit(WarnLog *log, WarnSink sink, void *ud, const char *source, int line, const char *msg);
/* "... and N more warnings", if any were held back; the log starts over. */
void warn_log_close(WarnLog *log, WarnSink sink, void *ud);

#endif
