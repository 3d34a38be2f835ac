/* Which EGL platform the egl backend renders on: the choice alone, apart
 * from EGL, so it can be checked without a GPU (tests/egl_platform_spec.lua).
 *
 * GLSANDBOX_EGL_PLATFORM asks for one: "surfaceless" (Mesa's, no display
 * server), "device" (EGL_EXT_platform_device: a GPU by its device, no
 * display server either) or "auto", the default: surfaceless when its driver
 * is hardware, else the first hardware device, else surfaceless in software,
 * else any device. */
#ifndef GLSANDBOX_EGL_PLATFORM_H
#define GLSANDBOX_EGL_PLATFORM_H

#include <stddef.h>

typedef enum { EGL_ASK_AUTO, EGL_ASK_SURFACELESS, EGL_ASK_DEVICE } EglPlatformAsk;

/* NULL or "" is auto. Returns 0, or -1 for a name it doesn't know. */
int egl_platform_parse(const char *text, EglPlatformAsk *ask);

typedef struct {
  int surfaceless_ok;        /* the surfaceless display initialised */
  int surfaceless_hardware;  /* ...on a hardware driver, not swrast */
  int ndevices;
  const int *device_hardware; /* per device: 1 hardware, 0 software */
} EglPlatformsFound;

/* The device to use (0..ndevices-1), EGL_USE_SURFACELESS, or EGL_USE_NONE
 * with the reason in err. */
#define EGL_USE_SURFACELESS (-1)
#define EGL_USE_NONE (-2)
int egl_platform_choose(EglPlatformAsk ask, const EglPlatformsFound *found, char *err, size_t errlen);

/* Whether choosing needs the device list: only when surfaceless won't do. */
int egl_platform_needs_devices(EglPlatformAsk ask, int surfaceless_ok, int surfaceless_hardware);

#endif
