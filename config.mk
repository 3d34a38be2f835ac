# glsandbox build settings. The Makefile holds the rules; change things here.

PREFIX ?= /usr/local
DESTDIR ?=
BINDIR = $(PREFIX)/bin
SHAREDIR = $(PREFIX)/share/glsandbox
LIBEXECDIR = $(PREFIX)/libexec/glsandbox

CC ?= cc
PKG_CONFIG ?= pkg-config

# Required flags live in GS_* so a user's CFLAGS add to them.
GS_WARNINGS = -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
GS_CFLAGS = -std=c11 -D_DEFAULT_SOURCE -DGL_GLEXT_PROTOTYPES $(GS_WARNINGS) \
  -DGLSANDBOX_SHARE='"$(SHAREDIR)"' -DGLSANDBOX_LIBEXEC='"$(LIBEXECDIR)"'
CFLAGS ?= -O2 -g

# The headless executable: OSMesa only. Never -lGL here: with libGL ahead of
# libOSMesa the gl* symbols bind to libGL and OSMesa renders nothing.
HEADLESS_PKGS = lua5.4 osmesa libpng
# The window executable: freeglut on libGL, no OSMesa.
WINDOW_PKGS = lua5.4 glut gl libpng

# Debian packages: to build, to run the tests, and for the benchmark.
# khronos-api (gl.xml), lua5.4 and lua-expat run bindings/generate/generate.lua,
# which regenerates the committed bindings/*_list.h (make generate).
BUILD_DEBS = gcc make pkg-config liblua5.4-dev libosmesa6-dev libpng-dev freeglut3-dev lua-dkjson \
  lua-filesystem lua-basexx khronos-api lua5.4 lua-expat
TEST_DEBS = lua-busted lua-check xvfb xdotool x11-apps imagemagick
BENCH_DEBS = lua-system python3-opengl python3-numpy python3-pil gnuplot-nox
