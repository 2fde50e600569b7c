// vislight, Gouraud and flat program: geometry stage declarations (at VTK's Light::Dec
// tag), used only when VTK draws with a geometry shader (edges, wide lines): pass-throughs.
in vec3 vlPosOrColorVSOut[];
out vec3 vlPosOrColorGSOut;
in vec3 vlBackColorVSOut[];
out vec3 vlBackColorGSOut;
