// vislight, Gouraud and flat program: geometry stage declarations (at VTK's Light::Dec
// tag), used only when VTK draws with a geometry shader (edges, wide lines): pass-throughs.
in vec3 vlPosOrColorVSOut[];
out vec3 vlPosOrColorGSOut;
in vec3 vlBackColorVSOut[];
out vec3 vlBackColorGSOut;
#ifdef VL_DATA_COLOR_CELL
in vec3 vlSpecVSOut[];
out vec3 vlSpecGSOut;
in vec3 vlBackSpecVSOut[];
out vec3 vlBackSpecGSOut;
#endif
