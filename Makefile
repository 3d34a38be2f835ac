# glsandbox: see config.mk for settings, README.md for the quick start.

include config.mk

COMMON_SRC = \
  $(sort $(wildcard bindings/*.c)) \
  core/camera.c core/gl_defaults.c core/image_defaults.c core/glu.c core/shapes.c core/shapes_teaset.c core/shape_emit.c core/sandbox.c core/scene.c core/image.c core/picture_load.c \
  core/frame.c core/compare.c core/render.c core/watch.c core/isolate.c core/worker.c core/module.c \
  core/output_file.c core/c_habits.c core/buffer_views.c core/bitmap_font.c core/frame_views.c core/gif_writer.c \
  core/backends/backend_choice.c core/backends/backend_exe.c
HEADLESS_SRC = core/main.c
WINDOW_SRC = core/window.c core/window_args.c core/window_live.c core/window_check.c core/window_views.c \
  core/window_shot.c core/backends/backend_glut.c core/keep.c

COMMON_OBJ = $(COMMON_SRC:%.c=build/obj/%.o)
HEADLESS_OBJ = $(HEADLESS_SRC:%.c=build/obj/%.o)
WINDOW_OBJ = $(WINDOW_SRC:%.c=build/obj/%.o)

# The headless backends are those pkg-config finds, OSMesa first (the
# default). Each is its own executable, build/glsandbox-NAME (each needs the
# gl* symbols of its own library); build/glsandbox picks one and execs it.
BACKENDS ?= $(strip $(if $(shell $(PKG_CONFIG) --exists $(OSMESA_PKGS) 2>/dev/null && echo y),osmesa) \
  $(if $(shell $(PKG_CONFIG) --exists $(EGL_PKGS) 2>/dev/null && echo y),egl))
ifneq ($(filter executables build/glsandbox build/glsandbox-%,$(MAKECMDGOALS)),)
ifeq ($(BACKENDS),)
$(error no headless backend: pkg-config finds neither $(OSMESA_PKGS) nor $(EGL_PKGS))
endif
endif
HEADLESS_EXES = build/glsandbox $(BACKENDS:%=build/glsandbox-%)
BACKEND_OBJ_osmesa = build/obj/core/backends/backend_osmesa.o
BACKEND_OBJ_egl = build/obj/core/backends/backend_egl.o build/obj/core/backends/egl_platform.o
BACKEND_PKGS_osmesa = $(OSMESA_PKGS)
BACKEND_PKGS_egl = $(EGL_PKGS)
# giflib ships no pkg-config file.
headless_libs = $(GLU_LIBS) $(shell $(PKG_CONFIG) --libs $(HEADLESS_PKGS) $(BACKEND_PKGS_$(1)) 2>/dev/null) -lgif -lm

WINDOW_LIBS = $(GLU_LIBS) $(shell $(PKG_CONFIG) --libs $(WINDOW_PKGS) 2>/dev/null) -lgif -lm
PKG_CFLAGS = $(shell $(PKG_CONFIG) --cflags lua5.4 libpng 2>/dev/null)

ALL_CFLAGS = $(GS_CFLAGS) -Icore -Icore/backends $(PKG_CFLAGS) $(CFLAGS) $(CPPFLAGS)

HEADERS = $(wildcard core/*.h core/backends/*.h bindings/*.h)

.PHONY: all executables deps generate run test test-lua test-window test-sanitize sanitize fuzz bench soak install \
  uninstall clean freeglut-ref man FORCE

# The backends are found once the packages are there: a second make.
all: build/.deps-build
	@$(MAKE) --no-print-directory executables

executables: $(HEADLESS_EXES) build/glsandbox-window build/glsandbox.1

# Missing Debian packages are installed here, as root or through sudo;
# where neither works, the exact command is printed and make stops.
build/.deps-build: config.mk
	@sh .ci/ensure-debs $(BUILD_DEBS)
	@sh .ci/ensure-debs --if-available $(BACKEND_DEBS)
	@mkdir -p build && touch $@

build/.deps-test: config.mk
	@sh .ci/ensure-debs $(TEST_DEBS)
	@mkdir -p build && touch $@

deps: build/.deps-build build/.deps-test

# The window's font as data for the headless executable, read from the
# installed freeglut (the headless executable links no freeglut).
build/gen/font_8x13.h: tools/font_from_freeglut.c | build/.deps-build
	@mkdir -p build/gen build/tools
	$(CC) $(ALL_CFLAGS) -o build/tools/font_from_freeglut $< $(shell $(PKG_CONFIG) --libs glut)
	build/tools/font_from_freeglut $@

build/obj/core/bitmap_font.o: build/gen/font_8x13.h
build/obj/core/bitmap_font.o: ALL_CFLAGS += -Ibuild/gen

# Every GLUT font, for glutBitmapCharacter and glutStrokeCharacter headless.
build/gen/glut_fonts.h: tools/glut_fonts_from_freeglut.c | build/.deps-build
	@mkdir -p build/gen build/tools
	$(CC) $(ALL_CFLAGS) -o build/tools/glut_fonts_from_freeglut $< $(shell $(PKG_CONFIG) --libs glut)
	build/tools/glut_fonts_from_freeglut $@

build/obj/bindings/glut_fonts.o: build/gen/glut_fonts.h
build/obj/bindings/glut_fonts.o: ALL_CFLAGS += -Ibuild/gen

build/obj/%.o: %.c $(HEADERS) | build/.deps-build
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

# The backends built in, for the launcher, --version and --backend; the
# object is rebuilt when they change.
build/.backends: FORCE
	@mkdir -p build && echo '$(BACKENDS)' | cmp -s - $@ || echo '$(BACKENDS)' > $@
build/obj/core/backends/backend_exe.o: build/.backends
build/obj/core/backends/backend_exe.o: ALL_CFLAGS += -DGLSANDBOX_BACKENDS='"$(BACKENDS)"'

# No library beyond libc: choosing a backend loads none of the other's.
build/glsandbox: build/obj/core/launcher.o build/obj/core/backends/backend_exe.o
	$(CC) $(LDFLAGS) -o $@ $^

# Kept: make would delete them as intermediates of the pattern rule.
.SECONDARY: $(HEADLESS_OBJ) $(BACKEND_OBJ_osmesa) $(BACKEND_OBJ_egl)
.SECONDEXPANSION:
build/glsandbox-%: $(COMMON_OBJ) $(HEADLESS_OBJ) $$(BACKEND_OBJ_$$*)
	$(CC) $(LDFLAGS) -o $@ $^ $(call headless_libs,$*)

build/glsandbox-window: $(COMMON_OBJ) $(WINDOW_OBJ)
	$(CC) $(LDFLAGS) -o $@ $^ $(WINDOW_LIBS)

# The man page, from the --help texts: the command list, then each command's own.
man: build/glsandbox.1
build/glsandbox.1: $(HEADLESS_EXES) scripts/glsandbox/*.lua tools/man_commands.sh
	sh tools/man_commands.sh build/glsandbox > build/man-include.txt
	help2man --no-info --name="fixed-function OpenGL labs in Lua, headless or in a window" \
	  --version-string="$$(build/glsandbox --version 2>/dev/null || echo unreleased)" \
	  --include=build/man-include.txt -o $@ build/glsandbox

# The constant, kind and glGet tables (bindings/*_list.h) from the GL
# registry; their output is committed, so a build never needs this.
generate: build/.deps-build
	lua5.4 bindings/generate/generate.lua

# The lab in a window where there is a display, else rendered to a PNG.
SCRIPT ?= examples/reflection/solution.lua
run: all
	@if [ -n "$$DISPLAY" ] && build/glsandbox run $(SCRIPT); then :; else \
	  build/glsandbox render $(SCRIPT) -o build/reflection.png && \
	  echo "no display: rendered $(SCRIPT) to build/reflection.png"; \
	fi

test: all build/.deps-test freeglut-ref
	@build/glsandbox test tests $(wildcard examples/*/tests)

# The structured display-list fuzzer, long (knobs: FUZZ_ITERATIONS,
# FUZZ_SECONDS, FUZZ_SEED, FUZZ_EXE; tests/fuzz_lists_run.lua says more).
fuzz: all
	@build/glsandbox exec tests/fuzz_lists_run.lua

# Both executables under AddressSanitizer and UndefinedBehaviorSanitizer,
# in a tree of their own (objects never mix with the plain build's), and
# the whole suite run against them: .ci/test-sanitize says how.
SANITIZE_DIR = build/asan
SANITIZE_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
SANITIZE_COMMON_OBJ = $(COMMON_SRC:%.c=$(SANITIZE_DIR)/obj/%.o)
SANITIZE_HEADLESS_OBJ = $(HEADLESS_SRC:%.c=$(SANITIZE_DIR)/obj/%.o)
SANITIZE_WINDOW_OBJ = $(WINDOW_SRC:%.c=$(SANITIZE_DIR)/obj/%.o)

$(SANITIZE_DIR)/obj/core/bitmap_font.o: build/gen/font_8x13.h
$(SANITIZE_DIR)/obj/core/bitmap_font.o: ALL_CFLAGS += -Ibuild/gen
$(SANITIZE_DIR)/obj/bindings/glut_fonts.o: build/gen/glut_fonts.h
$(SANITIZE_DIR)/obj/bindings/glut_fonts.o: ALL_CFLAGS += -Ibuild/gen

$(SANITIZE_DIR)/obj/%.o: %.c $(HEADERS) | build/.deps-build
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(SANITIZE_FLAGS) -c $< -o $@

# The same layout as the plain build: the launcher, one executable per backend.
$(SANITIZE_DIR)/obj/core/backends/backend_exe.o: build/.backends
$(SANITIZE_DIR)/obj/core/backends/backend_exe.o: ALL_CFLAGS += -DGLSANDBOX_BACKENDS='"$(BACKENDS)"'

$(SANITIZE_DIR)/build/glsandbox: $(SANITIZE_DIR)/obj/core/launcher.o $(SANITIZE_DIR)/obj/core/backends/backend_exe.o
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(SANITIZE_FLAGS) -o $@ $^

$(SANITIZE_DIR)/build/glsandbox-window: $(SANITIZE_COMMON_OBJ) $(SANITIZE_WINDOW_OBJ)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(SANITIZE_FLAGS) -o $@ $^ $(WINDOW_LIBS)

SANITIZE_BACKEND_OBJ_osmesa = $(BACKEND_OBJ_osmesa:build/obj/%=$(SANITIZE_DIR)/obj/%)
SANITIZE_BACKEND_OBJ_egl = $(BACKEND_OBJ_egl:build/obj/%=$(SANITIZE_DIR)/obj/%)
.SECONDARY: $(SANITIZE_HEADLESS_OBJ) $(SANITIZE_BACKEND_OBJ_osmesa) $(SANITIZE_BACKEND_OBJ_egl)
$(SANITIZE_DIR)/build/glsandbox-%: $(SANITIZE_COMMON_OBJ) $(SANITIZE_HEADLESS_OBJ) $$(SANITIZE_BACKEND_OBJ_$$*)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(SANITIZE_FLAGS) -o $@ $^ $(call headless_libs,$*)

sanitize: $(SANITIZE_DIR)/build/glsandbox $(BACKENDS:%=$(SANITIZE_DIR)/build/glsandbox-%) \
  $(SANITIZE_DIR)/build/glsandbox-window

test-sanitize: sanitize build/.deps-test freeglut-ref build/glsandbox.1
	@sh .ci/test-sanitize $(SANITIZE_DIR)

# The watch soak at length: 1000 mixed saves (a short one is in `make test`).
soak: all build/.deps-test
	@build/glsandbox exec tests/soak.lua 1000

bench: all
	@sh .ci/ensure-debs $(BENCH_DEBS)
	@build/glsandbox exec bench/run.lua
	@build/glsandbox exec bench/textures.lua
	@build/glsandbox exec bench/arrays.lua

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBEXECDIR) $(DESTDIR)$(SHAREDIR)/scripts/glsandbox
	install -m 755 build/glsandbox $(DESTDIR)$(BINDIR)/glsandbox
	install -m 755 build/glsandbox-window $(DESTDIR)$(LIBEXECDIR)/glsandbox-window
	for b in $(BACKENDS); do install -m 755 build/glsandbox-$$b $(DESTDIR)$(LIBEXECDIR)/; done
	install -m 644 scripts/glsandbox/*.lua $(DESTDIR)$(SHAREDIR)/scripts/glsandbox/
	cp -R examples editor docs $(DESTDIR)$(SHAREDIR)/
	install -d $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(BASH_COMPLETION_DIR)
	install -m 644 build/glsandbox.1 $(DESTDIR)$(MANDIR)/man1/glsandbox.1
	install -m 644 completions/glsandbox $(DESTDIR)$(BASH_COMPLETION_DIR)/glsandbox

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/glsandbox
	rm -rf $(DESTDIR)$(LIBEXECDIR) $(DESTDIR)$(SHAREDIR)
	rm -f $(DESTDIR)$(MANDIR)/man1/glsandbox.1 $(DESTDIR)$(BASH_COMPLETION_DIR)/glsandbox

clean:
	rm -rf build/obj build/glsandbox build/glsandbox-* build/.backends build/glsandbox.1 build/man-include.txt build/gen build/tools \
	  $(SANITIZE_DIR)

# The freeglut reference for tests/shapes_spec.lua: libglut's own shapes in
# a GLX window, and through OSMesa (libOSMesa linked first, so libglut's gl*
# calls bind to it). core/image.c writes through core/output_file.c, which
# also carries its Lua binding, hence lua5.4.
FREEGLUT_REF_SRC = tests/freeglut/shapes.c core/image.c core/output_file.c
build/tests/freeglut-shapes-glx: $(FREEGLUT_REF_SRC) $(HEADERS) | build/.deps-build
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -o $@ $(FREEGLUT_REF_SRC) $(shell $(PKG_CONFIG) --libs glut gl libpng lua5.4) -lm

build/tests/freeglut-shapes-osmesa: $(FREEGLUT_REF_SRC) $(HEADERS) | build/.deps-build
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -DSHAPES_OSMESA -o $@ $(FREEGLUT_REF_SRC) \
	  $(shell $(PKG_CONFIG) --libs osmesa) $(shell $(PKG_CONFIG) --libs glut libpng lua5.4) -lm

# freeglut's fonts drawn by libglut into OSMesa (tests/fonts_spec.lua).
build/tests/freeglut-fonts-osmesa: tests/freeglut/fonts.c core/image.c core/output_file.c $(HEADERS) | build/.deps-build
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -o $@ tests/freeglut/fonts.c core/image.c core/output_file.c \
	  $(shell $(PKG_CONFIG) --libs osmesa) $(shell $(PKG_CONFIG) --libs glut libpng lua5.4) -lm

freeglut-ref: build/tests/freeglut-shapes-glx build/tests/freeglut-shapes-osmesa build/tests/freeglut-fonts-osmesa
