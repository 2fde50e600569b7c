// vislight, Phong shading program (interpolation = "fragment"), vertex stage declarations
// (inserted at VTK's Normal::Dec tag).
//
// Normals go through OUR normal matrix, not VTK's normalMatrix: vlNormalMatrix is
// inverse(M)^T (via cofactors) or the naive mat3(M), as the scene's normal_matrix says.
//   mat4 vlViewToRel     view space -> camera-relative world space, T(-eye) * inverse(V)
//                        (V: VTK's world-to-view matrix; set when the camera moves). The
//                        position comes from VTK's view-space one, not from vertexMC:
//                        VTK may store a mesh's points shifted and scaled (its automatic
//                        VBO shift-scale) and undoes that in MCVCMatrix only.
//   mat3 vlNormalMatrix  object-space normal -> world-space normal
out vec3 vlPos;      // camera-relative world position
out vec3 vlNormal;   // world-space normal, not normalised (the lecture model uses it as is)
