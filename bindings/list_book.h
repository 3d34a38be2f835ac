/* Display-list accounting: what the scene's lists hold, charged as calls
 * are compiled and booked to each list's name at its glEndList. Every
 * binding that GL records into an open list charges here (through
 * need_context, or itself for a call costing more than one item). */
#ifndef GLSANDBOX_LIST_BOOK_H
#define GLSANDBOX_LIST_BOOK_H

#include "bind_state.h"

/* Display lists live in GL's memory, outside the script's memory cap, and
 * outlive the frame: a list name costs Mesa about 120 bytes even empty, a
 * compiled call or vertex about 20. Names are kept to 1..MAX_LIST_NAME
 * (which also bounds what a reused context must delete) and the calls and
 * vertices all lists of a scene hold to MAX_LIST_ITEMS, about 80 MiB. */
#define MAX_LIST_NAME 65536
#define MAX_LIST_ITEMS (1 << 22)

/* A call that GL records into the open display list, if one is open,
 * costing n items of MAX_LIST_ITEMS; raises the error when full. */
void list_charge(lua_State *L, BindState *B, long n);
/* glEndList, with the open list's items and calls booked to its name. */
void list_close(BindState *B);
void list_book_free(BindState *B);

#endif
