#ifndef GLSANDBOX_COMPARE_H
#define GLSANDBOX_COMPARE_H

#include <lua.h>

#include "frame.h"

typedef struct {
  int threshold, slack, stencil_mask, ignore_alpha, use_stencil;
  double allowed;
  int region[4];
  /* Only the pixels where mask's stencil is non-zero (mask_nonzero) or
   * zero: a region shaped like what a frame marked. NULL: every pixel. */
  const Frame *mask;
  int mask_nonzero;
} CompareOptions;

typedef struct {
  long compared, mismatched, slack_saved;
  int max_diff;
  int box[4];
  double fraction;
  int passed;
  int out_of_memory;  /* a lazy diff could not be made */
} CompareResult;

void compare_options_default(CompareOptions *o);
/* *diff_io, if diff_io and it are not NULL, is a frame of a's size painted
 * with the diff: red fails, yellow slack. With lazy and *diff_io NULL, the
 * diff is made at the first pixel that is not a plain match and left in
 * *diff_io (NULL when every pixel matched). */
CompareResult compare_frames(const Frame *a, const Frame *b, const CompareOptions *o, Frame **diff_io, int lazy);
int l_compare(lua_State *L);
int l_triptych(lua_State *L);

#endif
