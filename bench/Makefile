# The benchmark's native programs: the C twins of the Lua scenes and the
# process timer. Run from the top of the tree: make -f bench/Makefile
# (bench/run.lua does). They link OSMesa, libpng (the PNG writer glsandbox
# itself uses, so start-up to PNG compares like with like) and libm; never
# libGL, which would bind the gl* calls away from OSMesa.

include config.mk

BENCH_BUILD = build/bench
TWIN_COMMON = bench/twins/twin.c core/glu.c core/camera.c core/image.c core/output_file.c bindings/alpha_mask.c
TWIN_LIBS = $(GLU_LIBS) $(shell $(PKG_CONFIG) --libs osmesa libpng lua5.4) -lm
TWIN_CFLAGS = $(GS_CFLAGS) $(shell $(PKG_CONFIG) --cflags osmesa libpng lua5.4) $(CFLAGS)

TWINS = $(BENCH_BUILD)/reflection $(BENCH_BUILD)/points $(BENCH_BUILD)/points_arrays $(BENCH_BUILD)/teximage

all: $(TWINS) $(BENCH_BUILD)/proc_stat

$(BENCH_BUILD)/%: bench/twins/%.c $(TWIN_COMMON) bench/twins/twin.h core/glu.h core/camera.h core/image.h core/output_file.h \
  bindings/alpha_mask.h
	@mkdir -p $(BENCH_BUILD)
	$(CC) $(TWIN_CFLAGS) -o $@ $< $(TWIN_COMMON) $(TWIN_LIBS)

$(BENCH_BUILD)/proc_stat: bench/proc_stat.c
	@mkdir -p $(BENCH_BUILD)
	$(CC) $(GS_CFLAGS) $(CFLAGS) -o $@ $<

.PHONY: all
