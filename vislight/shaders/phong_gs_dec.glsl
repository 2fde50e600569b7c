// vislight, Phong shading program: geometry stage declarations (at VTK's Light::Dec tag),
// used only when VTK draws with a geometry shader (edges, wide lines): pass-throughs.
in vec3 vlPosVSOut[];
out vec3 vlPosGSOut;
in vec3 vlNormalVSOut[];
out vec3 vlNormalGSOut;
