# glsandbox build settings. The Makefile holds the rules; change things here.

PREFIX ?= /usr/local
DESTDIR ?=
BINDIR = $(PREFIX)/bin
SHAREDIR = $(PREFIX)/share/glsandbox
LIBEXECDIR = $(PREFIX)/libexec/glsandbox
MANDIR = $(PREFIX)/share/man
# Where bash-completion looks for a command's completion.
BASH_COMPLETION_DIR ?= $(or $(shell pkg-config --variable=completionsdir bash-completion 2>/dev/null),/usr/share/bash-completion/completions)

CC ?= cc
PKG_CONFIG ?= pkg-config

# Required flags live in GS_* so a user's CFLAGS add to them.
GS_WARNINGS = -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
GS_CFLAGS = -std=c11 -D_DEFAULT_SOURCE -DGL_GLEXT_PROTOTYPES $(GS_WARNINGS) \
  -DGLSANDBOX_SHARE='"$(SHAREDIR)"' -DGLSANDBOX_LIBEXEC='"$(LIBEXECDIR)"'
CFLAGS ?= -O2 -g

# The headless executables: one per backend found (see the Makefile). Never
# -lGL or -lOpenGL with OSMesa: with either ahead of libOSMesa the gl* symbols
# bind to glvnd and OSMesa renders nothing. EGL's gl* come from libOpenGL.
HEADLESS_PKGS = lua5.4 libpng
OSMESA_PKGS = osmesa
EGL_PKGS = egl opengl
# GLU is Mesa's own, linked statically into every executable. Its gl* calls
# then bind, at link time, to whichever library gives that executable its
# gl* (OSMesa, libOpenGL for EGL, libGL in the window): the shared
# libGLU.so.1 would instead bring libOpenGL into the OSMesa process, which
# is what breaks OSMesa. Its NURBS code is C++, hence libstdc++.
GLU_LIBS = -l:libGLU.a -lstdc++

# The window executable: freeglut on libGL, no OSMesa.
WINDOW_PKGS = lua5.4 glut gl x11 libpng

# Debian packages: to build, to run the tests, and for the benchmark.
# khronos-api (gl.xml), lua5.4 and lua-expat run bindings/generate/generate.lua,
# which regenerates the committed bindings/*_list.h (make generate).
BUILD_DEBS = gcc make pkg-config liblua5.4-dev libpng-dev freeglut3-dev lua-dkjson lua-yaml \
  lua-filesystem lua-socket khronos-api lua5.4 lua-expat libgif-dev help2man libegl-dev libegl1-mesa-dev libopengl-dev \
  libglu1-mesa-dev libx11-dev
# Installed where the distribution still has them (Mesa 25.1 removed OSMesa).
BACKEND_DEBS = libosmesa6-dev
TEST_DEBS = lua-busted lua-check xvfb xdotool x11-apps imagemagick man-db bash-completion chromium parallel
BENCH_DEBS = lua-system xvfb python3-opengl python3-numpy python3-pil gnuplot-nox
