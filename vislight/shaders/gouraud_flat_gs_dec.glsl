// vislight, Gouraud and flat program: geometry stage declarations (at VTK's Light::Dec
// tag), used only when VTK draws with a geometry shader (edges, wide lines): a pass-through.
in vec3 vlPosOrColorVSOut[];
out vec3 vlPosOrColorGSOut;
