#include "egl_platform.h"

#include <stdio.h>
#include <string.h>

int egl_platform_parse(const char *text, EglPlatformAsk *ask)
{
  if (!text || !*text || strcmp(text, "auto") == 0) *ask = EGL_ASK_AUTO;
  else if (strcmp(text, "surfaceless") == 0) *ask = EGL_ASK_SURFACELESS;
  else if (strcmp(text, "device") == 0) *ask = EGL_ASK_DEVICE;
  else return -1;
  return 0;
}

int egl_platform_needs_devices(EglPlatformAsk ask, int surfaceless_ok, int surfaceless_hardware)
{
  if (ask == EGL_ASK_SURFACELESS) return 0;
  if (ask == EGL_ASK_DEVICE) return 1;
  return !(surfaceless_ok && surfaceless_hardware);
}

static int first_device(const EglPlatformsFound *f, int hardware)
{
  for (int i = 0; i < f->ndevices; i++)
    if (!hardware || f->device_hardware[i]) return i;
  return EGL_USE_NONE;
}

int egl_platform_choose(EglPlatformAsk ask, const EglPlatformsFound *f, char *err, size_t errlen)
{
  int hw = first_device(f, 1), any = first_device(f, 0);
  switch (ask) {
  case EGL_ASK_SURFACELESS:
    if (f->surfaceless_ok) return EGL_USE_SURFACELESS;
    snprintf(err, errlen, "the surfaceless platform (EGL_MESA_platform_surfaceless) did not initialise");
    return EGL_USE_NONE;
  case EGL_ASK_DEVICE:
    if (hw != EGL_USE_NONE) return hw;
    if (any != EGL_USE_NONE) return any;
    snprintf(err, errlen, "the device platform (EGL_EXT_platform_device) lists no device");
    return EGL_USE_NONE;
  case EGL_ASK_AUTO:
    break;
  }
  if (f->surfaceless_ok && f->surfaceless_hardware) return EGL_USE_SURFACELESS;
  if (hw != EGL_USE_NONE) return hw;
  if (f->surfaceless_ok) return EGL_USE_SURFACELESS;
  if (any != EGL_USE_NONE) return any;
  snprintf(err, errlen, "neither the surfaceless platform nor any EGL device initialised");
  return EGL_USE_NONE;
}
