// vislight: the names of our varyings, as VTK names its own (first in the vertex and the
// fragment stage's declarations). With a geometry shader (pyvista's show_edges, wide
// lines) VTK renames "VSOut" to "GSOut" in the fragment stage, and *_gs_*.glsl pass ours
// through; without one, the vertex and the fragment stage meet at the VSOut names.
#define vlPos vlPosVSOut
#define vlNormal vlNormalVSOut
#define vlPosOrColor vlPosOrColorVSOut
#define vlBackColor vlBackColorVSOut
#define vlSpec vlSpecVSOut
#define vlBackSpec vlBackSpecVSOut
