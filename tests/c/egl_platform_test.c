/* egl_platform_choose over made-up platforms: what the egl backend picks on
 * machines this one is not (a GPU, no surfaceless platform, no device).
 * Prints one line per case: "ASK FOUND -> CHOICE". tests/backends_spec.lua
 * builds it and compares the whole output. */
#include "egl_platform.h"

#include <stdio.h>

static const char *ask_name(EglPlatformAsk a)
{
  return a == EGL_ASK_AUTO ? "auto" : a == EGL_ASK_SURFACELESS ? "surfaceless" : "device";
}

static void show(EglPlatformAsk ask, int surfaceless_ok, int surfaceless_hw, int n, const int *hw)
{
  EglPlatformsFound f = {surfaceless_ok, surfaceless_hw, n, hw};
  char err[200] = "";
  int use = egl_platform_choose(ask, &f, err, sizeof err);
  printf("%s surfaceless=%s devices=", ask_name(ask),
         !surfaceless_ok ? "none" : surfaceless_hw ? "hardware" : "software");
  for (int i = 0; i < n; i++) printf("%s%s", i ? "," : "", hw[i] ? "hw" : "sw");
  printf("%s needs_devices=%d -> ", n ? "" : "none", egl_platform_needs_devices(ask, surfaceless_ok, surfaceless_hw));
  if (use == EGL_USE_SURFACELESS) printf("surfaceless\n");
  else if (use >= 0) printf("device %d\n", use);
  else printf("none: %s\n", err);
}

int main(void)
{
  static const int sw[] = {0}, sw_hw[] = {0, 1}, hw_hw[] = {1, 1};
  const EglPlatformAsk asks[] = {EGL_ASK_AUTO, EGL_ASK_SURFACELESS, EGL_ASK_DEVICE};
  for (int a = 0; a < 3; a++) {
    show(asks[a], 1, 0, 1, sw);    /* this machine: llvmpipe both ways */
    show(asks[a], 1, 0, 2, sw_hw); /* software surfaceless, a GPU as device 1 */
    show(asks[a], 1, 1, 2, hw_hw); /* surfaceless on a GPU */
    show(asks[a], 0, 0, 2, sw_hw); /* no surfaceless platform (not Mesa) */
    show(asks[a], 0, 0, 0, sw);    /* nothing at all */
  }
  const char *names[] = {"", "auto", "surfaceless", "device", "gpu", NULL};
  for (int i = 0; names[i]; i++) {
    EglPlatformAsk ask = EGL_ASK_SURFACELESS;
    int rc = egl_platform_parse(i == 0 ? NULL : names[i], &ask);
    printf("parse %s -> %s\n", i == 0 ? "(unset)" : names[i], rc ? "unknown" : ask_name(ask));
  }
  return 0;
}
