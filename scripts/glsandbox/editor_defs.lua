-- Writes the editor support files from the sandbox itself:
--   editor/glsandbox.d.lua   lua-language-server definitions (---@meta):
--                            every binding with its signature and a line of
--                            doc, every constant with its value, the host
--                            globals and the callbacks a scene defines
--   editor/.luacheckrc       luacheck: the same globals, the callbacks as
--                            globals a script may define, and the standard
--                            library as the sandbox trims it
--
--   build/glsandbox exec scripts/glsandbox/editor_defs.lua [--check] [ROOT]
--
-- The names and values come from a scene that lists its own globals, so
-- they are what a script really sees. The kinds of each GL_* constant come
-- from bindings/enum_list.h and their phrases from bindings/kind_list.h
-- (both generated from gl.xml by bindings/generate/generate.lua); the signatures and docs of the functions are
-- below (SIGNATURES). A binding without a signature here, or a signature for
-- a binding that is gone, stops the generator with its name. --check writes
-- nothing and exits 1 when the files on disk differ from what it would
-- write (tests/editor_spec.lua checks the names both ways).

local gs = require "glsandbox"

-- {======  signatures: name, parameters, one line of doc, return type

-- Parameter types: number, integer, string, boolean (GL_TRUE/GL_FALSE or
-- 1/0), a table type such as number[], or the kind of GL constant it takes
-- (a K_* name of bindings/enums.h), which the definitions expand into
-- "integer a comparison function: GL_NEVER, GL_LESS, ...".
local SIGNATURES = {
  {"Capabilities, tests and masks", {
    {"glEnable", "cap:K_CAP", "Turns a capability on, such as GL_DEPTH_TEST, GL_STENCIL_TEST, GL_BLEND or GL_CULL_FACE."},
    {"glDisable", "cap:K_CAP", "Turns a capability off."},
    {"glIsEnabled", "cap:K_CAP", "Whether a capability is on.", "boolean"},
    {"glStencilFunc", "func:K_FUNC ref:integer mask:integer",
     "Sets the stencil test: a fragment passes where (ref & mask) func (stencil & mask)."},
    {"glStencilOp", "sfail:K_STENCIL_OP dpfail:K_STENCIL_OP dppass:K_STENCIL_OP",
     "What a fragment does to the stencil buffer when the stencil test fails, when it passes but the depth test fails, and when both pass."},
    {"glStencilMask", "mask:integer", "Which bits of the stencil buffer drawing may write."},
    {"glClearStencil", "s:integer", "The value glClear(GL_STENCIL_BUFFER_BIT) fills the stencil buffer with."},
    {"glColorMask", "red:boolean green:boolean blue:boolean alpha:boolean",
     "Which colour channels drawing may write; all GL_FALSE draws into the depth and stencil buffers only."},
    {"glDepthMask", "flag:boolean", "Whether drawing writes the depth buffer."},
    {"glDepthFunc", "func:K_FUNC", "The depth test's comparison (GL_LESS unless changed)."},
    {"glDepthRange", "near:number far:number", "Maps window depth to [near, far] in the depth buffer."},
    {"glClearDepth", "depth:number", "The value glClear(GL_DEPTH_BUFFER_BIT) fills the depth buffer with (1 unless changed)."},
    {"glCullFace", "mode:K_FACE", "Which faces GL_CULL_FACE discards: GL_BACK, GL_FRONT or GL_FRONT_AND_BACK."},
    {"glFrontFace", "mode:K_WINDING", "Which winding is a front face: GL_CCW (unless changed) or GL_CW. A mirroring scale flips it."},
    {"glAlphaFunc", "func:K_FUNC ref:number", "The alpha test: a fragment passes where its alpha func ref."},
    {"glScissor", "x:integer y:integer width:integer height:integer", "The rectangle GL_SCISSOR_TEST keeps, in pixels from the bottom left."},
  }},
  {"Blending and clearing", {
    {"glBlendFunc", "sfactor:K_BLEND_FACTOR dfactor:K_BLEND_FACTOR",
     "How GL_BLEND mixes: colour = source * sfactor + destination * dfactor."},
    {"glBlendFuncSeparate", "srcRGB:K_BLEND_FACTOR dstRGB:K_BLEND_FACTOR srcAlpha:K_BLEND_FACTOR dstAlpha:K_BLEND_FACTOR",
     "glBlendFunc with separate factors for colour and alpha."},
    {"glBlendEquation", "mode:K_BLEND_EQ", "How the two blended terms combine (GL_FUNC_ADD unless changed)."},
    {"glBlendColor", "red:number green:number blue:number alpha:number", "The colour GL_CONSTANT_COLOR and GL_CONSTANT_ALPHA use."},
    {"glLogicOp", "opcode:K_LOGIC_OP", "The bitwise operation GL_COLOR_LOGIC_OP applies to the colour buffer."},
    {"glClearColor", "red:number green:number blue:number alpha:number", "The colour glClear(GL_COLOR_BUFFER_BIT) fills with, each in 0..1."},
    {"glClear", "mask:K_CLEAR_BIT",
     "Fills the buffers named by mask, e.g. GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT."},
  }},
  {"Rasterisation", {
    {"glViewport", "x:integer y:integer width:integer height:integer", "The window rectangle normalised device coordinates map to, in pixels."},
    {"glPolygonMode", "face:K_FACE mode:K_POLYGON_MODE", "Draws polygons filled (GL_FILL), as outlines (GL_LINE) or as points (GL_POINT)."},
    {"glPolygonOffset", "factor:number units:number", "The depth offset GL_POLYGON_OFFSET_FILL adds, against z-fighting."},
    {"glLineWidth", "width:number", "Line width in pixels (> 0)."},
    {"glPointSize", "size:number", "Point size in pixels (> 0)."},
    {"glShadeModel", "mode:K_SHADE_MODEL", "GL_SMOOTH interpolates vertex colours; GL_FLAT uses one per primitive."},
    {"glHint", "target:K_HINT_TARGET mode:K_HINT_MODE", "A quality hint the implementation may ignore."},
    {"glPushAttrib", "mask:K_ATTRIB_BIT", "Saves the state groups in mask, such as GL_ENABLE_BIT | GL_STENCIL_BUFFER_BIT."},
    {"glPopAttrib", "", "Restores the state the matching glPushAttrib saved."},
    {"glFlush", "", "Sends queued commands on (the host does this after display())."},
    {"glFinish", "", "Waits until every queued command has run."},
  }},
  {"Matrices", {
    {"glMatrixMode", "mode:K_MATRIX_MODE", "Which stack the matrix calls change: GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE."},
    {"glLoadIdentity", "", "Replaces the current matrix with the identity."},
    {"glPushMatrix", "", "Pushes a copy of the current matrix; pair it with glPopMatrix."},
    {"glPopMatrix", "", "Pops the current matrix stack, back to what glPushMatrix saved."},
    {"glTranslatef", "x:number y:number z:number", "Multiplies the current matrix by a translation."},
    {"glTranslated", "x:number y:number z:number", "glTranslatef in double precision."},
    {"glScalef", "x:number y:number z:number", "Multiplies the current matrix by a scale; a negative factor mirrors (and flips the winding)."},
    {"glScaled", "x:number y:number z:number", "glScalef in double precision."},
    {"glRotatef", "angle:number x:number y:number z:number", "Multiplies the current matrix by a rotation of angle degrees about (x, y, z)."},
    {"glRotated", "angle:number x:number y:number z:number", "glRotatef in double precision."},
    {"glLoadMatrixf", "m:number[]", "Replaces the current matrix with 16 numbers, column-major."},
    {"glLoadMatrixd", "m:number[]", "glLoadMatrixf in double precision."},
    {"glMultMatrixf", "m:number[]", "Multiplies the current matrix by 16 numbers, column-major."},
    {"glMultMatrixd", "m:number[]", "glMultMatrixf in double precision."},
    {"glFrustum", "left:number right:number bottom:number top:number near:number far:number",
     "Multiplies the current matrix by a perspective projection (0 < near < far)."},
    {"glOrtho", "left:number right:number bottom:number top:number near:number far:number",
     "Multiplies the current matrix by an orthographic projection."},
    {"gluOrtho2D", "left:number right:number bottom:number top:number", "glOrtho with near -1 and far 1."},
    {"gluPerspective", "fovy:number aspect:number zNear:number zFar:number",
     "Multiplies the current matrix by a perspective projection: fovy in degrees, 0 < zNear < zFar."},
    {"gluLookAt", "eyeX:number eyeY:number eyeZ:number centerX:number centerY:number centerZ:number upX:number upY:number upZ:number",
     "Multiplies the current matrix by a viewing transform from eye towards center."},
  }},
  {"Drawing", {
    {"glBegin", "mode:K_PRIMITIVE", "Starts a primitive: the vertices up to glEnd are one draw (step mode stops after each)."},
    {"glEnd", "", "Ends the primitive glBegin started."},
    {"glRectf", "x1:number y1:number x2:number y2:number", "A filled rectangle in the z = 0 plane: one draw."},
    {"glRectd", "x1:number y1:number x2:number y2:number", "glRectf in double precision."},
    {"glRecti", "x1:integer y1:integer x2:integer y2:integer", "glRectf with integer corners."},
    {"glRects", "x1:integer y1:integer x2:integer y2:integer", "glRectf with short integer corners (-32768..32767)."},
    {"glRectfv", "v1:number[] v2:number[]", "glRectf with the corners as tables {x1, y1} and {x2, y2}."},
    {"glRectdv", "v1:number[] v2:number[]", "glRectd with the corners as tables {x1, y1} and {x2, y2}."},
    {"glRectiv", "v1:integer[] v2:integer[]", "glRecti with the corners as tables {x1, y1} and {x2, y2}."},
    {"glRectsv", "v1:integer[] v2:integer[]", "glRects with the corners as tables {x1, y1} and {x2, y2}."},
  }},
  {"Display lists", {
    {"glGenLists", "range:integer", "Reserves range consecutive list names and returns the first.", "integer"},
    {"glNewList", "list:integer mode:K_LIST_MODE", "Starts recording calls into a list (GL_COMPILE, or GL_COMPILE_AND_EXECUTE)."},
    {"glEndList", "", "Ends the recording glNewList started."},
    {"glCallList", "list:integer", "Runs a recorded list: one draw."},
    {"glDeleteLists", "list:integer range:integer", "Frees range lists starting at list."},
    {"glIsList", "list:integer", "Whether list names a recorded list.", "boolean"},
  }},
  {"Reading state", {
    {"glGetBooleanv", "pname:K_GET", "Reads state as booleans: one value, or a table of several.", "boolean|boolean[]"},
    {"glGetIntegerv", "pname:K_GET",
     "Reads state in its own type: a boolean, an integer (an enum as its value) or a number; a table for several values.",
     "integer|number|boolean|table"},
    {"glGetFloatv", "pname:K_GET", "Reads state in its own type; a table for several values (a matrix is 16 numbers, column-major).",
     "number|boolean|table"},
    {"glGetDoublev", "pname:K_GET", "Reads state in its own type, in double precision; a table for several values.",
     "number|boolean|table"},
    {"glGetError", "", "The oldest error GL recorded (GL_NO_ERROR if none), and clears it.", "integer"},
    {"glGetString", "name:K_STRING", "A description of the implementation: GL_VENDOR, GL_RENDERER, GL_VERSION, ...", "string|nil"},
  }},
  {"Lighting", {
    {"glLightfv", "light:K_LIGHT pname:K_LIGHT_PARAM params:number|number[]",
     "Sets a light parameter: a table for GL_POSITION {x, y, z, w}, GL_DIFFUSE {r, g, b, a}, ..."},
    {"glLightf", "light:K_LIGHT pname:K_LIGHT_PARAM param:number", "Sets a one-number light parameter such as GL_SPOT_CUTOFF."},
    {"glGetLightfv", "light:K_LIGHT pname:K_LIGHT_PARAM", "Reads a light parameter: a number, or a table for vector parameters.",
     "number|number[]"},
    {"glMaterialfv", "face:K_FACE pname:K_MATERIAL_PARAM params:number|number[]",
     "Sets a material parameter of the faces: a table for colours, a number for GL_SHININESS."},
    {"glMaterialf", "face:K_FACE pname:K_MATERIAL_PARAM param:number", "Sets a one-number material parameter (GL_SHININESS)."},
    {"glGetMaterialfv", "face:K_FACE pname:K_MATERIAL_PARAM",
     "Reads a material parameter of GL_FRONT or GL_BACK: a number, or a table for colours.", "number|number[]"},
    {"glLightModelfv", "pname:K_LIGHT_MODEL params:number|number[]|boolean",
     "Sets a light-model parameter: a table for GL_LIGHT_MODEL_AMBIENT, GL_TRUE/GL_FALSE for GL_LIGHT_MODEL_TWO_SIDE."},
    {"glLightModeli", "pname:K_LIGHT_MODEL param:integer|boolean", "Sets a one-value light-model parameter."},
    {"glColorMaterial", "face:K_FACE mode:K_COLOR_MATERIAL_MODE",
     "Which material parameters follow glColor while GL_COLOR_MATERIAL is on."},
  }},
  {"GLU quadrics", {
    {"gluNewQuadric", "", "A new quadric object (Mesa's libGLU); the collector deletes it when the script drops it.", "userdata"},
    {"gluDeleteQuadric", "quad:userdata", "Deletes a quadric; using it afterwards is an error."},
    {"gluQuadricDrawStyle", "quad:userdata draw:integer", "How the quadric draws: GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT."},
    {"gluQuadricNormals", "quad:userdata normal:integer", "The normals it gives: GLU_NONE, GLU_FLAT or GLU_SMOOTH."},
    {"gluQuadricOrientation", "quad:userdata orientation:integer", "Which way its normals point: GLU_OUTSIDE or GLU_INSIDE."},
    {"gluQuadricTexture", "quad:userdata texture:boolean", "Whether it gives texture coordinates."},
    {"gluSphere", "quad:userdata radius:number slices:integer stacks:integer", "A sphere centred on the origin: one draw."},
    {"gluCylinder", "quad:userdata base:number top:number height:number slices:integer stacks:integer",
     "A cylinder (a cone when top is 0) along +z from the origin, open at both ends: one draw."},
    {"gluDisk", "quad:userdata inner:number outer:number slices:integer loops:integer", "A disk (a ring when inner > 0) in the z = 0 plane: one draw."},
    {"gluPartialDisk", "quad:userdata inner:number outer:number slices:integer loops:integer start:number sweep:number",
     "A sector of a disk, start and sweep in degrees clockwise from +y: one draw."},
    {"gluErrorString", "error:integer", "GLU's words for a GL or GLU error code, or nil for an unknown one.", "string|nil"},
    {"gluGetString", "name:integer", "GLU_VERSION or GLU_EXTENSIONS of the libGLU in use.", "string|nil"},
  }},
  {"Selection and feedback", {
    {"glSelectBuffer", "size:integer", "Gives GL a host buffer of size values for the hit records of GL_SELECT mode."},
    {"glFeedbackBuffer", "size:integer type:integer",
     "Gives GL a host buffer of size values for GL_FEEDBACK mode: GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE or GL_4D_COLOR_TEXTURE."},
    {"glRenderMode", "mode:integer",
     "GL_RENDER, GL_SELECT or GL_FEEDBACK. Leaving a mode returns GL's count (-1 on overflow) and the buffer's values as C reads them.",
     "integer, table"},
    {"glInitNames", "", "Empties the name stack."},
    {"glPushName", "name:integer", "Pushes a name for the hit records."},
    {"glPopName", "", "Pops the top name."},
    {"glLoadName", "name:integer", "Replaces the top name."},
    {"glPassThrough", "token:number", "Puts a GL_PASS_THROUGH_TOKEN and token into the feedback."},
    {"gluPickMatrix", "x:number y:number width:number height:number viewport:integer[]",
     "Narrows the projection to a pick region around (x, y) in window pixels."},
    {"gluProject", "objX:number objY:number objZ:number model:number[] proj:number[] viewport:integer[]",
     "Window coordinates of an object point, or false when GLU fails.", "number|boolean, number, number"},
    {"gluUnProject", "winX:number winY:number winZ:number model:number[] proj:number[] viewport:integer[]",
     "Object coordinates of a window point, or false for a singular matrix.", "number|boolean, number, number"},
  }},
  {"GLU tessellation", {
    {"gluNewTess", "", "A new polygon tessellator (Mesa's libGLU); collected when the script drops it.", "userdata"},
    {"gluDeleteTess", "tess:userdata", "Deletes a tessellator; using it afterwards is an error."},
    {"gluTessCallback", "tess:userdata which:integer fn:function|nil",
     "Sets the callable GLU calls for GLU_TESS_BEGIN, _VERTEX, _END, _ERROR, _EDGE_FLAG, _COMBINE or a _DATA form; a GL binding such as glVertex3dv works too."},
    {"gluTessProperty", "tess:userdata which:integer value:number|integer|boolean",
     "GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY or GLU_TESS_TOLERANCE."},
    {"gluGetTessProperty", "tess:userdata which:integer", "Reads a tessellator property.", "number|integer|boolean"},
    {"gluTessNormal", "tess:userdata x:number y:number z:number", "The polygon's normal (0, 0, 0: GLU finds it)."},
    {"gluTessBeginPolygon", "tess:userdata data:any", "Starts a polygon; data goes to the _DATA callbacks."},
    {"gluTessBeginContour", "tess:userdata", "Starts a contour of the polygon."},
    {"gluTessEndContour", "tess:userdata", "Ends the contour."},
    {"gluTessVertex", "tess:userdata coords:number[] data:any",
     "A vertex at coords[1..3]; data is what the vertex callback gets."},
    {"gluTessEndPolygon", "tess:userdata", "Tessellates the polygon: the callbacks run now."},
    {"gluBeginPolygon", "tess:userdata", "GLU 1.1: gluTessBeginPolygon and gluTessBeginContour."},
    {"gluNextContour", "tess:userdata type:integer", "GLU 1.1: ends a contour and starts the next."},
    {"gluEndPolygon", "tess:userdata", "GLU 1.1: gluTessEndContour and gluTessEndPolygon."},
  }},
  {"GLU NURBS", {
    {"gluNewNurbsRenderer", "", "A new NURBS renderer (Mesa's libGLU); collected when the script drops it.", "userdata"},
    {"gluDeleteNurbsRenderer", "nurb:userdata", "Deletes a NURBS renderer; using it afterwards is an error."},
    {"gluNurbsCallback", "nurb:userdata which:integer fn:function|nil",
     "GLU_NURBS_ERROR, or in GLU_NURBS_TESSELLATOR mode GLU_NURBS_BEGIN, _VERTEX, _NORMAL, _COLOR, _END."},
    {"gluNurbsProperty", "nurb:userdata property:integer value:number|integer|boolean",
     "GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_NURBS_MODE, GLU_U_STEP, ..."},
    {"gluGetNurbsProperty", "nurb:userdata property:integer", "Reads a NURBS property.", "number|integer|boolean"},
    {"gluLoadSamplingMatrices", "nurb:userdata model:number[] proj:number[] viewport:integer[]",
     "The matrices GLU samples with when GLU_AUTO_LOAD_MATRIX is off."},
    {"gluBeginSurface", "nurb:userdata", "Starts a NURBS surface."},
    {"gluEndSurface", "nurb:userdata", "Ends the surface: GLU draws it now."},
    {"gluBeginCurve", "nurb:userdata", "Starts a NURBS curve."},
    {"gluEndCurve", "nurb:userdata", "Ends the curve: GLU draws it now."},
    {"gluBeginTrim", "nurb:userdata", "Starts a trimming loop of the surface."},
    {"gluEndTrim", "nurb:userdata", "Ends the trimming loop."},
    {"gluNurbsSurface",
     "nurb:userdata sKnotCount:integer sKnots:number[] tKnotCount:integer tKnots:number[] sStride:integer tStride:integer control:table sOrder:integer tOrder:integer type:integer",
     "A NURBS surface: control nested as C's array ([u][v][xyz]) or flat, read with the strides."},
    {"gluNurbsCurve", "nurb:userdata knotCount:integer knots:number[] stride:integer control:table order:integer type:integer",
     "A NURBS curve, or a trimming curve with GLU_MAP1_TRIM_2/3."},
    {"gluPwlCurve", "nurb:userdata count:integer points:table stride:integer type:integer",
     "A piecewise-linear trimming curve: GLU_MAP1_TRIM_2 or GLU_MAP1_TRIM_3."},
  }},
  {"Evaluators", {
    {"glMap1f", "target:integer u1:number u2:number stride:integer order:integer points:table",
     "A one-dimensional evaluator: points nested as C's array or flat, read with the stride."},
    {"glMap1d", "target:integer u1:number u2:number stride:integer order:integer points:table", "glMap1f in double precision."},
    {"glMap2f", "target:integer u1:number u2:number ustride:integer uorder:integer v1:number v2:number vstride:integer vorder:integer points:table",
     "A two-dimensional evaluator: points[u][v] = {x, y, z} or flat, read with the strides."},
    {"glMap2d", "target:integer u1:number u2:number ustride:integer uorder:integer v1:number v2:number vstride:integer vorder:integer points:table",
     "glMap2f in double precision."},
    {"glMapGrid1f", "un:integer u1:number u2:number", "The grid glEvalMesh1 and glEvalPoint1 step over."},
    {"glMapGrid1d", "un:integer u1:number u2:number", "glMapGrid1f in double precision."},
    {"glMapGrid2f", "un:integer u1:number u2:number vn:integer v1:number v2:number", "The grid glEvalMesh2 and glEvalPoint2 step over."},
    {"glMapGrid2d", "un:integer u1:number u2:number vn:integer v1:number v2:number", "glMapGrid2f in double precision."},
    {"glEvalCoord1f", "u:number", "Evaluates the enabled one-dimensional maps at u (a vertex)."},
    {"glEvalCoord1d", "u:number", "glEvalCoord1f in double precision."},
    {"glEvalCoord2f", "u:number v:number", "Evaluates the enabled two-dimensional maps at (u, v)."},
    {"glEvalCoord2d", "u:number v:number", "glEvalCoord2f in double precision."},
    {"glEvalCoord1fv", "u:number[]", "glEvalCoord1f from a table."},
    {"glEvalCoord1dv", "u:number[]", "glEvalCoord1d from a table."},
    {"glEvalCoord2fv", "uv:number[]", "glEvalCoord2f from a table."},
    {"glEvalCoord2dv", "uv:number[]", "glEvalCoord2d from a table."},
    {"glEvalPoint1", "i:integer", "Evaluates at grid point i."},
    {"glEvalPoint2", "i:integer j:integer", "Evaluates at grid point (i, j)."},
    {"glEvalMesh1", "mode:integer i1:integer i2:integer", "Draws the grid's points i1..i2: GL_POINT or GL_LINE. One draw."},
    {"glEvalMesh2", "mode:integer i1:integer i2:integer j1:integer j2:integer",
     "Draws the grid's mesh: GL_POINT, GL_LINE or GL_FILL. One draw."},
    {"glGetMapfv", "target:integer query:integer", "GL_ORDER, GL_DOMAIN or GL_COEFF of a map.", "number|table"},
    {"glGetMapdv", "target:integer query:integer", "glGetMapfv in double precision.", "number|table"},
    {"glGetMapiv", "target:integer query:integer", "glGetMapfv rounded to integers.", "integer|table"},
  }},
  {"GLUT", {
    {"glutInitDisplayMode", "mode:integer",
     "At the top level: the buffers the scene gets, e.g. GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL. No stencil buffer without GLUT_STENCIL."},
    {"glutInitWindowSize", "width:integer height:integer", "At the top level: the window's size in pixels (--size overrides it)."},
    {"glutInitWindowPosition", "x:integer y:integer", "At the top level: where the window would open (recorded; the host places it)."},
    {"glutInit", "", "As C's glutInit(&argc, argv): accepted, with any arguments."},
    {"glutCreateWindow", "title:string",
     "Makes the window with the display mode so far; from here the top level may call GL, as C's main() calls init().", "integer"},
    {"glutMainLoop", "", "Hands over to the host, which then calls reshape and display; nothing after it may run."},
    {"glutDisplayFunc", "func:function", "Registers the function that draws each frame."},
    {"glutReshapeFunc", "func:function|nil", "Registers reshape(width, height): once before the first display, then on each resize."},
    {"glutKeyboardFunc", "func:function|nil", "Registers keyboard(key, x, y): key is the character."},
    {"glutSpecialFunc", "func:function|nil", "Registers special(key, x, y) for GLUT_KEY_F1 ... GLUT_KEY_INSERT."},
    {"glutMouseFunc", "func:function|nil", "Registers mouse(button, state, x, y)."},
    {"glutMotionFunc", "func:function|nil", "Registers motion(x, y): the mouse moved with a button down."},
    {"glutPassiveMotionFunc", "func:function|nil", "Registers passive(x, y): the mouse moved with no button down."},
    {"glutIdleFunc", "func:function|nil", "Registers idle(): between frames (once a frame headless); nil stops it."},
    {"glutVisibilityFunc", "func:function|nil", "Registers visibility(state): GLUT_VISIBLE once the window shows, GLUT_NOT_VISIBLE."},
    {"glutEntryFunc", "func:function|nil", "Registers entry(state): the mouse entered (GLUT_ENTERED) or left (GLUT_LEFT)."},
    {"glutTimerFunc", "msecs:integer func:function value:integer",
     "Calls func(value) once, msecs from now (simulated 60 Hz frames headless, real time in the window)."},
    {"glutGetModifiers", "", "In an input callback: GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_CTRL | GLUT_ACTIVE_ALT held; 0 elsewhere.", "integer"},
    {"glutCreateMenu", "func:function", "Makes a menu, current from now, calling func(value) on a choice; returns its id.", "integer"},
    {"glutSetMenu", "menu:integer", "Makes a menu current."},
    {"glutGetMenu", "", "The current menu's id, 0 if none.", "integer"},
    {"glutAddMenuEntry", "label:string value:integer", "Adds an entry to the current menu."},
    {"glutAttachMenu", "button:integer", "Opens the current menu on this mouse button in the window (recorded headless)."},
    {"glutDetachMenu", "button:integer", "Frees the button again."},
    {"glutGet", "state:integer",
     "GLUT_ELAPSED_TIME (milliseconds; 1/60 s steps when rendering headless), GLUT_WINDOW_WIDTH, GLUT_WINDOW_HEIGHT, GLUT_WINDOW_*_SIZE, GLUT_INIT_*.", "integer"},
    {"glutPostRedisplay", "", "Asks for display() to run again."},
    {"glutSwapBuffers", "", "Accepted for C habits: the host swaps after display()."},
    {"glutSolidCube", "size:number", "A solid cube of edge size centred on the origin: one draw."},
    {"glutWireCube", "size:number", "A wire cube of edge size centred on the origin: one draw."},
    {"glutSolidSphere", "radius:number slices:integer stacks:integer", "A solid sphere centred on the origin: one draw."},
    {"glutWireSphere", "radius:number slices:integer stacks:integer", "A wire sphere centred on the origin: one draw."},
    {"glutSolidCone", "base:number height:number slices:integer stacks:integer", "A solid cone along +z from the origin: one draw."},
    {"glutWireCone", "base:number height:number slices:integer stacks:integer", "A wire cone along +z from the origin: one draw."},
    {"glutSolidTorus", "innerRadius:number outerRadius:number sides:integer rings:integer", "A solid torus around the z axis: one draw."},
    {"glutWireTorus", "innerRadius:number outerRadius:number sides:integer rings:integer", "A wire torus around the z axis: one draw."},
    {"glutSolidCylinder", "radius:number height:number slices:integer stacks:integer", "A solid cylinder along +z from the origin, closed at both ends: one draw."},
    {"glutWireCylinder", "radius:number height:number slices:integer stacks:integer", "A wire cylinder along +z from the origin: one draw."},
    {"glutSolidTeapot", "size:number", "The solid Utah teapot, wound clockwise as freeglut's: one draw."},
    {"glutWireTeapot", "size:number", "The wire Utah teapot: one draw."},
    {"glutSolidTeacup", "size:number", "The solid Utah teacup, wound clockwise as freeglut's: one draw."},
    {"glutWireTeacup", "size:number", "The wire Utah teacup: one draw."},
    {"glutSolidTeaspoon", "size:number", "The solid Utah teaspoon: one draw."},
    {"glutWireTeaspoon", "size:number", "The wire Utah teaspoon: one draw."},
    {"glutSolidTetrahedron", "", "A solid regular tetrahedron with its vertices on the unit sphere: one draw."},
    {"glutWireTetrahedron", "", "A wire regular tetrahedron with its vertices on the unit sphere: one draw."},
    {"glutSolidOctahedron", "", "A solid regular octahedron with its vertices on the unit sphere: one draw."},
    {"glutWireOctahedron", "", "A wire regular octahedron with its vertices on the unit sphere: one draw."},
    {"glutSolidDodecahedron", "", "A solid regular dodecahedron of radius sqrt(3): one draw."},
    {"glutWireDodecahedron", "", "A wire regular dodecahedron of radius sqrt(3): one draw."},
    {"glutSolidIcosahedron", "", "A solid regular icosahedron with its vertices on the unit sphere: one draw."},
    {"glutWireIcosahedron", "", "A wire regular icosahedron with its vertices on the unit sphere: one draw."},
    {"glutSolidRhombicDodecahedron", "", "A solid rhombic dodecahedron centred on the origin: one draw."},
    {"glutWireRhombicDodecahedron", "", "A wire rhombic dodecahedron centred on the origin: one draw."},
    {"glutSolidSierpinskiSponge", "num_levels:integer offset:number[] scale:number",
     "A solid Sierpinski sponge of 4^num_levels tetrahedra (levels 0..8), moved by offset {x, y, z}: one draw."},
    {"glutWireSierpinskiSponge", "num_levels:integer offset:number[] scale:number",
     "A wire Sierpinski sponge of 4^num_levels tetrahedra (levels 0..8), moved by offset {x, y, z}: one draw."},
  }},
}

-- The host's own globals, beside GL's.
local HOST = [[
---@class glsandbox.Camera
---@field eye? number[] where the camera is, {x, y, z}
---@field target? number[] the point it looks at, {x, y, z}
---@field up? number[] which way is up, {x, y, z} (default {0, 1, 0})
---@field fovy? number vertical field of view in degrees
---@field near? number distance to the near plane (> 0)
---@field far? number distance to the far plane (> near)

--- Turns the host's orbit camera on (without it, GL's identity matrices
--- hold, as in C). At the top level: the scene's starting camera, camera{}
--- for the default one. In a callback: moves the camera. With no argument:
--- returns the camera.
---@param view? glsandbox.Camera
---@return glsandbox.Camera
function camera(view) end

--- Prints to the terminal (and the window's console); a test can read it as
--- frame.output.
---@param ... any
function print(...) end

--- Loads NAME.lua from the script's own folder (dots are folders), once; a
--- save of that file reloads the scene too.
---@param name string
---@return any
function require(name) end

---@class glsandbox.Picture
---@field width integer
---@field height integer
---@field data string RGBA bytes, 4 a pixel, the picture's top row first
---@field format integer GL_RGBA
---@field type integer GL_UNSIGNED_BYTE

--- Loads a PNG from the script's own folder as pixels glTexImage2D and
--- glDrawPixels take: glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, p.width,
--- p.height, 0, p.format, p.type, p.data). A save of the file reloads the
--- scene too.
---@param name string
---@return glsandbox.Picture
function load_image(name) end

--- A table that survives hot reloads: put in it what should carry over.
---@type table
keep = {}
]]

-- The callbacks a scene defines; the host calls them as GLUT would.
local CALLBACKS = {
  {"init", "", "Runs once, after the GL context exists and before the first display()."},
  {"display", "", "Draws one frame. The host clears nothing and swaps after it returns."},
  {"keyboard", "key:string x:integer y:integer", "A key was pressed: key is the character, (x, y) the mouse position."},
  {"special", "key:integer x:integer y:integer", "A special key was pressed: GLUT_KEY_F1 ... GLUT_KEY_INSERT."},
  {"mouse", "button:integer state:integer x:integer y:integer",
   "A mouse button (GLUT_LEFT_BUTTON ...) went GLUT_DOWN or GLUT_UP at (x, y)."},
  {"reshape", "width:integer height:integer", "The window's size changed."},
  {"idle", "", "Runs when nothing else is happening; call glutPostRedisplay() to animate."},
}

-- }======

local GLUT_DOCS = {
  {"^GLUT_KEY_", "a special key, passed to special(key, x, y)"},
  {"_BUTTON$", "a mouse button, passed to mouse(button, state, x, y)"},
  {"^GLUT_UP$", "a mouse button state, passed to mouse(button, state, x, y)"},
  {"^GLUT_DOWN$", "a mouse button state, passed to mouse(button, state, x, y)"},
  {"^GLUT_WINDOW_", "a state for glutGet"},
  {"^GLUT_INIT_", "a state for glutGet"},
  {"^GLUT_SCREEN_", "a state for glutGet"},
  {"^GLUT_ACTIVE_", "a modifier bit of glutGetModifiers()"},
  {"VISIBLE$", "a state passed to visibility(state)"},
  {"^GLUT_ENTERED$", "a state passed to entry(state)"},
  {"^GLUT_LEFT$", "a state passed to entry(state)"},
  {"^GLUT_ELAPSED_TIME$", "a state for glutGet: milliseconds since the start"},
  {"^GLUT_RGBA?$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_SINGLE$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_DOUBLE$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_ACCUM$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_ALPHA$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_DEPTH$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_STENCIL$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_MULTISAMPLE$", "a display-mode bit for glutInitDisplayMode"},
  {"^GLUT_INDEX$", "a display-mode bit for glutInitDisplayMode"},
  {"", "a GLUT constant, with <GL/freeglut_std.h>'s value"},
}

local STD_LIBS = {"coroutine", "math", "os", "string", "table", "utf8"}

-- A scene that prints each global of its sandbox: name, type, value, and
-- for the standard library tables their fields.
-- Listed in two renders, the constants and the rest, so that neither
-- answer passes the output a render captures (MAX_CAPTURED_OUTPUT).
local LIST_GLOBALS = [[
local lines = {}
for name, value in pairs(_G) do
  local t = type(value)
  if not name:match(PATTERN) then
    -- listed by the other render
  elseif t == "table" and name ~= "_G" and name ~= "keep" then
    local fields = {}
    for k in pairs(value) do fields[#fields + 1] = k end
    table.sort(fields)
    lines[#lines + 1] = name .. "\ttable\t" .. table.concat(fields, " ")
  else
    lines[#lines + 1] = name .. "\t" .. t .. "\t" .. (t == "number" and math.tointeger(value) or tostring(value))
  end
end
table.sort(lines)
print(table.concat(lines, "\n"))
function display() end
]]

local M = {}

-- The sandbox's globals: {name = {type=, value=, fields=}}.
function M.sandbox_globals()
  local output = {}
  for _, pattern in ipairs({"^[A-Z]", "^[^A-Z]"}) do
    local source = ("local PATTERN = %q\n"):format(pattern) .. LIST_GLOBALS
    local frame, err, extras = gs.render("(glsandbox globals)", {source = source, size = 1})
    if not frame then error("listing the sandbox's globals failed: " .. err.message, 0) end
    output[#output + 1] = extras.output
  end
  local globals = {}
  for line in table.concat(output):gmatch("[^\n]+") do
    local name, t, rest = line:match("^([^\t]+)\t([^\t]+)\t?(.*)$")
    local g = {type = t}
    if t == "number" then g.value = math.tointeger(tonumber(rest)) or tonumber(rest)
    elseif t == "boolean" then g.value = rest == "true"
    elseif t == "table" then
      g.fields = {}
      for f in rest:gmatch("%S+") do g.fields[#g.fields + 1] = f end
    end
    globals[name] = g
  end
  return globals
end

function M.is_binding_name(name)
  return name:match("^gl") ~= nil or name:match("^GL") ~= nil
end

local function read(path)
  local f, err = io.open(path, "rb")
  if not f then error(("cannot read %s: %s (run from the source tree, or give its folder)"):format(path, err), 0) end
  local text = f:read("a")
  f:close()
  return text
end

-- Kinds per constant from enum_list.h, phrases and names from kind_list.h.
local function load_kinds(root)
  local phrases, order = {}, {}
  for kind, phrase in read(root .. "/bindings/kind_list.h"):gmatch('X%((K_[%w_]+),%s*"([^"]*)"%)') do
    phrases[kind] = phrase
    order[#order + 1] = kind
  end
  local kinds, listed = {}, {}
  for name, spec in read(root .. "/bindings/enum_list.h"):gmatch("X%((GL_[%w_]+),%s*0x%x+,%s*([^%)]*)%)") do
    local set = {}
    for k in spec:gmatch("K_[%w_]+") do set[#set + 1] = k end
    kinds[name] = set
    listed[#listed + 1] = name
  end
  local members = {}  -- kind -> names in list order
  for _, name in ipairs(listed) do
    for _, k in ipairs(kinds[name]) do
      members[k] = members[k] or {}
      table.insert(members[k], name)
    end
  end
  return {phrases = phrases, order = order, of = kinds, listed = listed, members = members}
end

local function param_doc(kinds, t)
  local k = t
  local phrase = kinds.phrases[k]
  if not phrase then return nil end
  local names = kinds.members[k] or {}
  local shown = {}
  for i = 1, math.min(#names, 8) do shown[i] = names[i] end
  local more = #names > 8 and (", ... (%d in all)"):format(#names) or ""
  return phrase .. ": " .. table.concat(shown, ", ") .. more
end

local function parse_params(spec)
  local out = {}
  for word in spec:gmatch("%S+") do
    local name, t = word:match("^([%w_]+):(.+)$")
    assert(name, "bad parameter '" .. word .. "'")
    out[#out + 1] = {name = name, type = t}
  end
  return out
end

local function lua_type_of(kinds, t)
  if t:match("^K_") then
    assert(kinds.phrases[t], "no kind " .. t .. " in bindings/kind_list.h")
    return "integer"
  end
  return t
end

local function function_block(kinds, entry)
  local name, params, doc, ret = entry[1], parse_params(entry[2]), entry[3], entry[4]
  local out = {"--- " .. doc}
  local names = {}
  for _, p in ipairs(params) do
    local d = param_doc(kinds, p.type)
    local t = lua_type_of(kinds, p.type)
    if p.type == "boolean" then t, d = "boolean|integer", "GL_TRUE or GL_FALSE (1 and 0 work too)" end
    out[#out + 1] = ("---@param %s %s%s"):format(p.name, t, d and (" " .. d) or "")
    names[#names + 1] = p.name
  end
  if ret then out[#out + 1] = "---@return " .. ret end
  out[#out + 1] = ("function %s(%s) end"):format(name, table.concat(names, ", "))
  return table.concat(out, "\n")
end

local function constant_doc(kinds, name, value)
  if name == "GL_TRUE" or name == "GL_FALSE" then
    return "a Lua boolean here, not 1 or 0: in Lua 0 is true, so `if glIsEnabled(x)` and `== GL_TRUE` keep their C meaning"
  end
  if name:match("^GLU_") then return "a GLU constant, with <GL/glu.h>'s value" end
  if name:match("^GLUT_") then
    for _, rule in ipairs(GLUT_DOCS) do
      if name:match(rule[1]) then return rule[2] end
    end
  end
  local set = kinds.of[name]
  if not set or #set == 0 then return "a GL constant" end
  local phrases = {}
  for _, k in ipairs(set) do phrases[#phrases + 1] = kinds.phrases[k] or k end
  return table.concat(phrases, "; ")
end

local function literal(name, value)
  if type(value) == "boolean" then return tostring(value) end
  if name:match("^GL_") then return ("0x%04X"):format(value) end
  return tostring(value)
end

-- The image calls' sections and the rest of GL 1.x's, before GLUT's.
local glut_at = #SIGNATURES
for k, section in ipairs(require "glsandbox.editor_defs_images") do
  table.insert(SIGNATURES, glut_at + k - 1, section)
end
glut_at = #SIGNATURES
for k, section in ipairs(require "glsandbox.editor_defs_fixed") do
  table.insert(SIGNATURES, glut_at + k - 1, section)
end

-- Checks that SIGNATURES and the sandbox's functions name the same set.
local function check_signatures(globals)
  local signed, problems = {}, {}
  for _, section in ipairs(SIGNATURES) do
    for _, entry in ipairs(section[2]) do
      if signed[entry[1]] then problems[#problems + 1] = entry[1] .. " has two signatures" end
      signed[entry[1]] = true
      local g = globals[entry[1]]
      if not g or g.type ~= "function" then
        problems[#problems + 1] = entry[1] .. " has a signature but the sandbox has no such function; remove it"
      end
    end
  end
  local names = {}
  for name, g in pairs(globals) do
    if M.is_binding_name(name) and g.type == "function" and not signed[name] then names[#names + 1] = name end
  end
  table.sort(names)
  for _, name in ipairs(names) do
    problems[#problems + 1] = name .. " is a binding without a signature; add it to SIGNATURES in scripts/glsandbox/editor_defs.lua"
  end
  if #problems > 0 then error("editor definitions:\n  " .. table.concat(problems, "\n  "), 0) end
end

local function constants_in_order(kinds, globals)
  local out, seen = {}, {}
  local function add(name)
    local g = globals[name]
    if g and (g.type == "number" or g.type == "boolean") and not seen[name] then
      seen[name] = true
      out[#out + 1] = name
    end
  end
  add("GL_TRUE")
  add("GL_FALSE")
  for _, name in ipairs(kinds.listed) do add(name) end
  local rest = {}
  for name, g in pairs(globals) do
    if M.is_binding_name(name) and not seen[name] and (g.type == "number" or g.type == "boolean") then rest[#rest + 1] = name end
  end
  table.sort(rest, function(a, b)
    if a:match("^GLUT_") ~= b:match("^GLUT_") then return b:match("^GLUT_") ~= nil end
    return a < b
  end)
  for _, name in ipairs(rest) do add(name) end
  return out
end

-- GLUT's fonts: opaque values, as C's font pointers are.
local function fonts_in_order(globals)
  local fonts = {}
  for name, g in pairs(globals) do
    if name:match("^GLUT_") and g.type == "userdata" then fonts[#fonts + 1] = name end
  end
  table.sort(fonts)
  return fonts
end

function M.definitions(kinds, globals)
  local parts = {[[
---@meta glsandbox
-- glsandbox scene scripts: every binding, constant, host global and callback
-- a scene sees, for lua-language-server (completion, signatures, hovers).
-- Generated by `build/glsandbox exec scripts/glsandbox/editor_defs.lua`
-- from the sandbox itself; do not edit. editor/README.md says how to point
-- VS Code and Neovim at it.
]]}
  parts[#parts + 1] = "-- {====== host globals\n\n" .. HOST .. "\n-- }======"
  local cb = {"-- {====== callbacks: define these; the host calls them as GLUT would"}
  for _, entry in ipairs(CALLBACKS) do cb[#cb + 1] = function_block(kinds, entry) end
  cb[#cb + 1] = "-- }======"
  parts[#parts + 1] = table.concat(cb, "\n\n")
  for _, section in ipairs(SIGNATURES) do
    local s = {"-- {====== " .. section[1]}
    for _, entry in ipairs(section[2]) do s[#s + 1] = function_block(kinds, entry) end
    s[#s + 1] = "-- }======"
    parts[#parts + 1] = table.concat(s, "\n\n")
  end
  local c = {"-- {====== constants"}
  for _, name in ipairs(constants_in_order(kinds, globals)) do
    local value = globals[name].value
    c[#c + 1] = ("--- %s\n%s = %s"):format(constant_doc(kinds, name, value), name, literal(name, value))
  end
  for _, name in ipairs(fonts_in_order(globals)) do
    c[#c + 1] = ("--- a GLUT font: an opaque value, as C's font pointers are\n---@type lightuserdata\n%s = nil"):format(name)
  end
  c[#c + 1] = "-- }======"
  parts[#parts + 1] = table.concat(c, "\n\n")
  return table.concat(parts, "\n\n") .. "\n"
end

local function quoted_list(names, indent)
  local lines, line = {}, indent
  for i, n in ipairs(names) do
    local item = ('"%s",'):format(n)
    if #line + #item + 1 > 100 and line ~= indent then
      lines[#lines + 1] = line
      line = indent
    end
    line = line .. (line == indent and "" or " ") .. item
    if i == #names then lines[#lines + 1] = line end
  end
  return table.concat(lines, "\n")
end

function M.luacheckrc(globals)
  local std, host, bindings = {}, {"camera", "load_image", "print", "require"}, {}
  local std_tables = {}
  for name, g in pairs(globals) do
    if M.is_binding_name(name) then
      bindings[#bindings + 1] = name
    elseif name ~= "keep" and name ~= "camera" and name ~= "print" and name ~= "require" and name ~= "load_image" then
      if g.type == "table" and name ~= "_G" then std_tables[#std_tables + 1] = name else std[#std + 1] = name end
    end
  end
  table.sort(std)
  table.sort(std_tables)
  table.sort(bindings)
  local callbacks = {}
  for _, entry in ipairs(CALLBACKS) do callbacks[#callbacks + 1] = entry[1] end
  local out = {[[
-- luacheck configuration for glsandbox scene scripts: a misspelled GL name
-- (glStencilFunk) is reported at its line before the script runs.
-- Generated by `build/glsandbox exec scripts/glsandbox/editor_defs.lua`
-- from the sandbox itself; do not edit. editor/README.md says how to use it.

std = "glsandbox"
-- A lab defines its helpers (drawFloor, drawCube) as globals at the top
-- level, and the host calls the callbacks, which the script itself never
-- does: neither is a mistake.
allow_defined_top = true
ignore = {"131"}  -- unused global variable
max_line_length = false

stds.glsandbox = {
  -- The callbacks a scene defines for the host to call, and the table that
  -- survives reloads.
  globals = {
]] .. quoted_list(callbacks, "    ") .. "\n" .. [[
    keep = {other_fields = true, read_only = false},
  },
  read_globals = {
    -- Lua's standard library as the sandbox has it (no io, no debug, os trimmed).
]] .. quoted_list(std, "    ")}
  for _, name in ipairs(std_tables) do
    out[#out + 1] = ("    %s = {fields = {%s}},"):format(name,
      (quoted_list(globals[name].fields, ""):gsub("\n", " "):gsub(",$", "")))
  end
  out[#out + 1] = "    -- The host's globals."
  out[#out + 1] = quoted_list(host, "    ")
  out[#out + 1] = "    -- OpenGL, GLU and GLUT."
  out[#out + 1] = quoted_list(bindings, "    ")
  out[#out + 1] = "  },\n}"
  return table.concat(out, "\n") .. "\n"
end

-- The two files' text: {["editor/glsandbox.d.lua"] = text, ...}.
function M.generate(root)
  local globals = M.sandbox_globals()
  check_signatures(globals)
  local kinds = load_kinds(root)
  for _, lib in ipairs(STD_LIBS) do
    assert(globals[lib] and globals[lib].type == "table", "the sandbox has no " .. lib .. " table")
  end
  return {
    ["editor/glsandbox.d.lua"] = M.definitions(kinds, globals),
    ["editor/.luacheckrc"] = M.luacheckrc(globals),
  }
end

local function main(argv)
  local check, root = false, nil
  for _, a in ipairs(argv) do
    if a == "--check" then check = true else root = a end
  end
  root = root or (debug.getinfo(1, "S").source:match("^@(.*)/scripts/glsandbox/[^/]*$") or ".")
  local files = M.generate(root)
  local stale = {}
  for _, rel in ipairs({"editor/glsandbox.d.lua", "editor/.luacheckrc"}) do
    local path = root .. "/" .. rel
    if check then
      local f = io.open(path, "rb")
      local now = f and f:read("a")
      if f then f:close() end
      if now ~= files[rel] then stale[#stale + 1] = path end
    else
      local f = assert(io.open(path, "wb"))
      assert(f:write(files[rel]))
      assert(f:close())
      io.write("wrote ", path, "\n")
    end
  end
  if #stale > 0 then
    io.stderr:write("out of date: ", table.concat(stale, ", "),
      "; run build/glsandbox exec scripts/glsandbox/editor_defs.lua\n")
    return 1
  end
  return 0
end

if arg and arg[0] and arg[0]:match("editor_defs%.lua$") then
  return main({...})
end
return M
