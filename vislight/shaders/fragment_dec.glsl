// vislight fragment stage: declarations (inserted at VTK's Normal::Dec tag).
in vec3 vlPosRel;
in vec3 vlPosMC;
in vec3 vlNormal;
in vec3 vlFront;
in vec3 vlBack;
