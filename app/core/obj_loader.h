// Loading Wavefront OBJ meshes (positions, normals and faces) with errors a user can act on.
#pragma once
#include "core/mesh.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

struct ObjLoadResult {
    std::optional<Mesh> mesh;  // set only when errors is empty
    // Each "FILE:LINE: what is wrong (what is accepted)", "FILE: what is wrong" for the file as a
    // whole, or "FILE: cannot open: reason".
    std::vector<std::string> errors;
};

// At most this many errors are listed, then one more line counting the rest.
constexpr std::size_t kMaxObjErrors = 20;

// Reads v, vt, vn and f (all index forms: v, v/vt, v//vn, v/vt/vn; negative (relative) indices;
// polygons with more than 3 corners, fan-triangulated). o, g, s, usemtl, mtllib, l, p, comments
// and blank lines are accepted and ignored; any other keyword is an error naming it. Normals given
// in the file are used as given (normalised); vertices are split per distinct (position, texture
// coordinates, normal) triple. Where a face corner has no normal, area-weighted normals are
// computed for those vertices. The mesh is then fitted to the unit sphere (fit_unit_sphere) so any
// model appears at a sensible size. Where every face corner names a vt, the mesh gets those
// texture coordinates (u, v; a third number w is read and not used) and tangent frames from them
// (compute_uv_tangents); otherwise it has neither (Mesh::has_tangent_frame). An index must name an
// element defined on an earlier line; non-finite numbers and zero-length normals are errors.
ObjLoadResult load_obj(const std::filesystem::path& path);
ObjLoadResult parse_obj(std::string_view text, const std::string& file_name_for_errors);

}  // namespace shadelab
