# The lifecycle twins (tests/lifecycle_spec.lua builds them): each C GLUT
# program twice, linked with tests/twins/glut_headless.c on OSMesa (never
# libGL, which would bind the gl* calls away from OSMesa; GLU static, as
# the executables link it) and linked with freeglut for a real window.
# Run from the top of the tree: make -f tests/twins/Makefile

include config.mk

TWIN_BUILD = build/twins
TWIN_NAMES = identity reshape_projection stencil_reshape timers_idle callbacks
# The GLU twins (tests/glu_spec.lua).
GLU_TWIN_NAMES = quadrics select feedback tess nurbs bezier
# The texture and pixel twins (tests/images_spec.lua).
IMAGE_TWIN_NAMES = tex_filters tex_units pixel_ops picture
# The rest of fixed-function GL 1.x (tests/fixed_function_spec.lua).
FIXED_TWIN_NAMES = vertex_forms fog_teapots clip_sphere stipple accum_aa arrays_mesh
HEADLESS_TWINS = $(TWIN_NAMES:%=$(TWIN_BUILD)/%-headless) $(GLU_TWIN_NAMES:%=$(TWIN_BUILD)/%-headless) \
  $(IMAGE_TWIN_NAMES:%=$(TWIN_BUILD)/%-headless) $(FIXED_TWIN_NAMES:%=$(TWIN_BUILD)/%-headless)
WINDOW_TWINS = $(TWIN_NAMES:%=$(TWIN_BUILD)/%-window)
TWIN_CFLAGS = $(GS_CFLAGS) $(shell $(PKG_CONFIG) --cflags osmesa libpng lua5.4) $(CFLAGS)

all: $(HEADLESS_TWINS) $(WINDOW_TWINS)

# GLUT's shapes come from core/shapes.c, which computes them as freeglut does.
TWIN_SHAPES = core/shapes.c core/shapes_teaset.c core/shape_emit.c
$(TWIN_BUILD)/%-headless: tests/twins/%.c tests/twins/glut_headless.c core/image.c core/image.h core/output_file.c \
  bindings/alpha_mask.c bindings/alpha_mask.h $(TWIN_SHAPES) core/shapes.h
	@mkdir -p $(TWIN_BUILD)
	$(CC) $(TWIN_CFLAGS) -o $@ $< tests/twins/glut_headless.c core/image.c core/output_file.c bindings/alpha_mask.c \
	  $(TWIN_SHAPES) \
	  $(GLU_LIBS) $(shell $(PKG_CONFIG) --libs osmesa libpng lua5.4) -lm

$(TWIN_BUILD)/%-window: tests/twins/%.c
	@mkdir -p $(TWIN_BUILD)
	$(CC) $(TWIN_CFLAGS) -o $@ $< -lglut -lGLU -lGL -lm

.PHONY: all
