// Back-face culling that shows nothing new. Culling back faces halves the triangles a closed mesh
// sends to the rasteriser and spares the shading of back faces that the depth test would
// overwrite (on llvmpipe most of a frame). It is only safe where no back face can be seen: the mesh
// must be a closed surface wound counter-clockwise seen from outside, and the eye (with the whole
// near-plane rectangle, which clipping would open) outside it. Then every ray from the eye first
// meets the surface where it enters the solid, on a front face, and the back faces lie behind.
// (A silhouette pixel that a back face won in a depth tie may go to the front face instead.)
#pragma once
#include "core/lab_state.h"
#include "core/mesh.h"

namespace shadelab {

// Every edge (a, b) of a triangle is the edge (b, a) of exactly one other (closed and consistently
// wound) and the signed volume is positive (counter-clockwise seen from outside). Vertices at the
// same place count as one (the sphere's and the torus's seams, the cube's hard edges). The sphere,
// the torus and the cube are; the plane and the teapot are not.
bool is_closed_outward(const Mesh& mesh);

// Back faces of a closed mesh within bounding_radius of its origin cannot show when drawn with the
// state's model M = T R S and seen by viewer at aspect: no scale is zero, and the bounding sphere
// in the world (centre T, radius bounding_radius times the largest |scale|, as R keeps lengths)
// stays farther from the eye than the farthest corner of the near-plane rectangle,
// near * sqrt(1 + t^2 + (a t)^2) with t = tan(fov / 2) and a = max(aspect, 1 / aspect), as fov
// spans the shorter side.
bool back_faces_hidden(float bounding_radius, const LabState& state, const Camera& viewer, float aspect);

}  // namespace shadelab
