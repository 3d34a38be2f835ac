/* Every file glsandbox writes (PNGs, trace JSON, the grader's results) goes
 * through here, so an output path means the same thing everywhere:
 *   - a regular file, or a path that doesn't exist yet, is replaced
 *     atomically (a temporary file in the same folder, then a rename), so a
 *     reader such as an image viewer never sees half a file;
 *   - a symbolic link is followed: its target is written the same way, and
 *     the link stays a link;
 *   - a FIFO, a character device or any other non-regular file is opened and
 *     written through, never renamed over (as root a rename over a device
 *     node would replace it for the whole machine);
 *   - "-" is standard output.
 * Every write, flush and close is checked, and the message names the path
 * the user gave and the system's reason ("No space left on device"). */
#ifndef GLSANDBOX_OUTPUT_FILE_H
#define GLSANDBOX_OUTPUT_FILE_H

#include <lua.h>
#include <stddef.h>
#include <stdio.h>

#define OUTPUT_STDOUT "-"

typedef struct {
  FILE *stream;
  int is_stdout;
  int failed_errno;      /* the first write error seen, 0 if none */
  char shown[1024];      /* the path as given, for messages */
  char final_path[4096]; /* renamed onto at commit; "" when written through */
  char temp_path[4096];  /* the temporary file; "" when written through */
} OutputFile;

/* Opens path for writing as described above. Returns 0, or -1 with
 * "cannot write PATH: reason" in err. */
int output_file_open(OutputFile *o, const char *path, char *err, size_t errlen);

/* Writes len bytes; a failure is remembered and reported by the commit. */
int output_file_write(OutputFile *o, const void *data, size_t len);

/* Flushes, closes and (for a replaced file) renames into place. On any
 * failure, now or in an earlier write, the temporary file is removed, the
 * old file is left as it was, and err says why. Returns 0 or -1. */
int output_file_commit(OutputFile *o, char *err, size_t errlen);

/* Like output_file_commit, for a file that must never replace another:
 * puts the finished temporary file at path (in the folder it was opened
 * in) only if nothing is there, atomically (a hard link, so two writers
 * can't both win). Returns 0 (the temporary is gone), 1 when path exists
 * (the temporary is kept: call again with another name, or discard), or -1
 * with err (the temporary is removed). */
int output_file_commit_new(OutputFile *o, const char *path, char *err, size_t errlen);

/* Gives up: closes and removes the temporary file, keeps the old file. */
void output_file_discard(OutputFile *o);

/* The whole of data to path: open, write, commit. */
int output_file_save(const char *path, const void *data, size_t len, char *err, size_t errlen);

/* gs.write_file(path, text) -> true | nil, "cannot write PATH: reason" */
void output_file_lua_open(lua_State *L);

#endif
