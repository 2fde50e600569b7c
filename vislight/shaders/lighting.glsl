// vislight: the lighting equations, shared by the vertex and the fragment stage.
//
// OpenGL's fixed-function lighting (OpenGL 2.1, section 2.14.1), the same formulas as
// vislight/core/lighting.py (the numpy reference), per RGB channel, in camera-relative world
// space (world axes, origin at the eye: small numbers, so float32 stays precise for objects
// far from the world origin):
//
//   lambert, phong, blinn-phong:
//     I   = e + Ga*ka + sum_i f_i * (Ia_i*ka + Id_i*kd*max(n.l_i, 0) + Is_i*ks*S_i)
//     f_i = spot_i / (kc + kl*d + kq*d^2)     (directional lights: kc = 1, kl = kq = 0)
//     spot_i = max(-l_i.s_i, 0)^exponent inside the cone, 0 outside (no cone: 1)
//     S = max(r.v, 0)^shininess * [n.l > 0],   r = reflect(-l, n)      (phong)
//     S = max(n.h, 0)^shininess * [n.l > 0],   h = normalize(l + v)    (blinn-phong)
//   lecture (the lecture's vertex shader, flaws included, summed over the lights):
//     b = dot(normalize(light - p), n)        n not re-normalised, b not clamped
//     I = sum_i f_i * (0.5*b + 0.5*max(dot(reflect(-l, n), c), 0)^8) * kd
//
// What does not vary over the surface is multiplied once, on the CPU
// (vislight/render/shader.py, light_products): the products of the material, the lights'
// colours, the terms switched on and the model's constants arrive as the per-light
// colours A_i, D_i, S_i and the base colour E, so the shader reads few uniforms (on
// llvmpipe, a software rasteriser, a uniform read costs far more than the arithmetic):
//
//     I = E + sum_i f_i * (A_i + D_i * dn_i + S_i * S'_i)
//     (E = e + Ga*ka, A_i = Ia_i*ka, D_i = Id_i*kd, S_i = Is_i*ks; each 0 with its term
//     off; lecture: E = A_i = 0, D_i = S_i = 0.5*kd, the lights' colours ignored; a
//     directional light's f_i is 1, so its A_i is added to E once, and sent as 0)
//
// The uniforms are declared by VTK (custom uniforms, at the CustomUniforms::Dec tag):
//   int  vlModel        0 lambert, 1 phong, 2 blinn-phong, 3 lecture
//   int  vlInterp       0 flat, 1 vertex (Gouraud), 2 fragment (Phong shading)
//   int  vlLightCount   the enabled lights (0..8), packed at the front of the arrays:
//   mat4 vlLightGeom[8] columns: [0] xyz camera-relative position (w = 1), or, for a
//                       directional light, a point FAR along the direction to it (w = 0;
//                       the shader does not read w); [1] xyz spot axis (unit), w cos(cutoff)
//                       (-2: no cone); [2] kc, kl, kq, spot exponent; [3] a directional
//                       light's unit vector to it (0 for the others; read by VL_D)
//   mat4 vlLightColor[8] columns: [0] A_i, [1] D_i, [2] S_i (xyz), as above (0 for lambert's
//                       S_i, which has no specular term)
//   vec3 vlBaseColor    E, as above
//   vec3 vlBaseAmbient  Ga*ka + the directional lights' A_i (0 with the ambient term off,
//                       and for the lecture): the part of E that a data colour multiplies
//                       (VL_DATA_COLOR, below)
//   vec4 vlViewer       v = normalize(xyz - p): a local viewer has xyz = 0 (the eye, w = 1),
//                       an infinite one a point FAR along v (w = 0, not read here)
//   float vlShininess   the exponent: the material's, or the lecture's 8
//   float vlNormalMode   1: re-normalise n (the scene's normal matrices); 0: n as the
//                        matrix leaves it (the transform lab's "inverse-transpose-
//                        unnormalized"); -1: the lecture (n as the matrix leaves it, n.l
//                        not clamped, the highlight not gated by n.l > 0)
//
// FAR = 1e15 (render/shader.py): far enough that xyz - p rounds to xyz in float32 for any
// |p| below 3e7 (so l and v are the exact directions), near enough that |xyz|^2 stays a
// float32 (no overflow); reading no w saves two uniform reads and a select per fragment.
//
// Two kinds of program (vislight/rendering/shader.py):
//
// * written for the scene's lights (VL_LIGHT_PLAN defined: VL_D(0) VL_P(1) ..., what each
//   enabled light is): each light lit by the code its kind needs, at a constant index, no
//   loop, as VTK writes its own lighting. This is what draws, once built: with pyvista's
//   five-light kit the loop below cost 1.5x VTK's frame, this 1.0x (docs/bench.md);
// * for any lights (no VL_LIGHT_PLAN): a loop to the uniform count vlLightCount, with the
//   spot test compiled in only with VL_SPOT_LIGHTS (the *_spot programs: a spot test costs
//   five uniform reads and a pow per light and fragment, 7% of a frame at 10k triangles,
//   and llvmpipe would run it for every light, cone or not). The four are built in the
//   GUI's first frame and draw while the planned program for new lights is built, so no
//   click waits for a compile (vislight/rendering/scene_view.py).
//
// The body has no branch on a value that varies (llvmpipe runs both sides of every branch):
// the models share one pow, and its base is a select of two scalar expressions
// (docs/bench.md, "Fill-bound frames", has what each choice costs).

// v / |v|, or 0 for a zero vector (the select is on the scalar, not on the vector: on
// llvmpipe every vector op is three; measured 0.4-1.7% of a 10k-triangle frame)
vec3 vlSafeNormalize(vec3 v)
{
  float len2 = dot(v, v);
  return v * (len2 > 1e-30 ? inversesqrt(len2) : 0.0);
}

// Light i's share, from l (the unit vector to it) and f (its attenuation and spot factor),
// added to the two sums: ad, the ambient and diffuse part (what a data colour multiplies:
// it stands in for ka and kd's colour), and sp, the specular part (n, v as vlShadeParts
// has them). `ambient` false: the light's A_i is not read (a directional light's is in E).
void vlAddLit(int i, vec3 l, float f, bool ambient, vec3 n, vec3 v, float ndlFloor,
              bool blinn, inout vec3 ad, inout vec3 sp)
{
  float ndl = dot(n, l);
  // the highlight's base from dot products, no reflect and no half vector:
  //   phong, lecture: r.v = dot(reflect(-l, n), v) = 2 (n.l)(n.v) - l.v   (any length of n)
  //   blinn-phong: (n.h)^s = ((n.l + n.v)^2 / |l+v|^2)^(s/2), |l+v|^2 = 2 + 2 l.v (l, v
  //   unit), so no square root (measured: 2.3-2.7% of a 10k-triangle frame); the
  //   exponent halves instead (a uniform select)
#if defined(VL_MODEL) && VL_MODEL == 0
  float s = 0.0;  // a program planned for lambert: no highlight to compute
#else
  float ndv = dot(n, v);
  float ldv = dot(l, v);
  float nh = max(ndl + ndv, 0.0);
  float hh = 2.0 + 2.0 * ldv;
  float c = blinn ? (hh > 1e-30 ? nh * nh / hh : 0.0)
                  : max(2.0 * ndl * ndv - ldv, 0.0);
  // ndlFloor: 0, or -1e30 for the lecture (n.l neither clamped nor gating the highlight)
  float s = ndl > ndlFloor ? pow(c, blinn ? 0.5 * vlShininess : vlShininess) : 0.0;
#endif
  float dn = max(ndl, ndlFloor);
  mat4 k = vlLightColor[i];
  ad += f * (ambient ? k[0].xyz + dn * k[1].xyz : dn * k[1].xyz);
  sp += (f * s) * k[2].xyz;
}

// A light at a position (column 0; a directional light's is FAR along its direction, so
// the same code lights it, with kc = 1 and kl = kq = 0): its direction and attenuation.
// With `cone`, the spot factor too (a light without a cone has cos(cutoff) = -2 and
// exponent 0: a factor of 1).
void vlAddPlaced(int i, bool cone, vec3 n, vec3 p, vec3 v, float ndlFloor, bool blinn,
                 inout vec3 ad, inout vec3 sp)
{
  mat4 g = vlLightGeom[i];
  vec3 toL = g[0].xyz - p;
  float d2 = dot(toL, toL);
  float inv = inversesqrt(max(d2, 1e-30));
  vec3 l = toL * inv;
  float d = d2 * inv;
  float spot = 1.0;
  if (cone)  // a constant at every call: the compiler keeps the test or drops it
  {
    float cs = -dot(l, g[1].xyz);
    spot = cs >= g[1].w ? pow(max(cs, 1e-30), g[2].w) : 0.0;
  }
  float f = spot / (g[2].x + d * (g[2].y + d * g[2].z));
  vlAddLit(i, l, f, true, n, v, ndlFloor, blinn, ad, sp);
}

#ifdef VL_LIGHT_PLAN
// A program written for the scene's lights (VL_LIGHT_PLAN, from
// vislight/scene/uniforms.py light_plan: VL_D(0) VL_P(1) ... one per enabled light): each
// light is lit by the code its kind needs, at a constant index, with no loop. A
// directional light's unit vector is column 3 (no normalisation, no attenuation), and its
// ambient is in E.
#define VL_D(i) vlAddLit(i, vlLightGeom[i][3].xyz, 1.0, false, n, v, ndlFloor, blinn, ad, sp);
#define VL_P(i) vlAddPlaced(i, false, n, p, v, ndlFloor, blinn, ad, sp);
#define VL_S(i) vlAddPlaced(i, true, n, p, v, ndlFloor, blinn, ad, sp);
#endif

// n: the normal (as given), p: the camera-relative position. The sums over the lights:
// ad = sum_i f_i (A_i + D_i dn_i), sp = sum_i f_i S_i S'_i (unclamped).
void vlShadeParts(vec3 n, vec3 p, out vec3 ad, out vec3 sp)
{
#ifdef VL_MODEL
  // a planned program's model (0 lambert ... 3 lecture, as vlModel), a constant: only the
  // highlight it has is computed (measured: 6% of a frame with five lights)
  bool blinn = VL_MODEL == 2;
  float ndlFloor = VL_MODEL == 3 ? -1e30 : 0.0;
#else
  bool blinn = vlModel == 2;
  float ndlFloor = vlNormalMode < -0.5 ? -1e30 : 0.0;
#endif
  // the lecture uses n with the length the matrix gave it, and so does the transform
  // lab's "inverse transpose without re-normalisation" (vlNormalMode <= 0)
  n = vlNormalMode > 0.5 ? vlSafeNormalize(n) : n;
  vec3 v = vlSafeNormalize(vlViewer.xyz - p);
  ad = vec3(0.0);
  sp = vec3(0.0);
#ifdef VL_LIGHT_PLAN
  VL_LIGHT_PLAN
#else
  // any lights, to the uniform count: a do-while, since llvmpipe tests a loop's
  // condition at its end, so a for loop would run its body once more with every lane
  // masked off (measured: one light cost as two). With no light on, slot 0 holds zero
  // colours and adds nothing.
  int i = 0;
  do
  {
#ifdef VL_SPOT_LIGHTS
    vlAddPlaced(i, true, n, p, v, ndlFloor, blinn, ad, sp);
#else
    vlAddPlaced(i, false, n, p, v, ndlFloor, blinn, ad, sp);
#endif
    ++i;
  } while (i < vlLightCount);
#endif
}

// n: the normal (as given), p: the camera-relative position. Returns the unclamped colour.
vec3 vlShade(vec3 n, vec3 p)
{
  vec3 ad, sp;
  vlShadeParts(n, p, ad, sp);
  return vlBaseColor + ad + sp;
}

#ifdef VL_DATA_COLOR
// Colour by data (VL_DATA_COLOR: the actor shows scalars): the colour c VTK mapped (the
// lookup table's, or the data's own RGB) multiplies ka and kd, as VTK's ColorMaterial
// makes it the ambient and the diffuse colour:
//   I = e + c*(Ga*ka + sum_i f_i (A_i + D_i dn_i)) + sum_i f_i S_i S'_i
// vlBaseAmbient is Ga*ka plus the directional lights' A_i (E is e plus it without data).
// The lecture's highlight is kd's too, so c multiplies it there.
vec3 vlWithColor(vec3 ad, vec3 sp, vec3 c)
{
  return vlBaseColor - vlBaseAmbient + c * (vlBaseAmbient + ad) + (vlModel == 3 ? c * sp : sp);
}
// The fragment's data colour, from VTK's own Color::Impl (ambientColor = Ambient * c,
// diffuseColor = Diffuse * c, whichever of VTK's paths: colour texture, vertex colours
// or cell colours); white when the property has neither (only the fragment stage).
#define vlFragmentDataColor (diffuseIntensity > 0.0 ? diffuseColor / diffuseIntensity : (ambientIntensity > 0.0 ? ambientColor / ambientIntensity : vec3(1.0)))
#endif
