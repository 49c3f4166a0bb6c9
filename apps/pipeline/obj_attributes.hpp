#pragma once
// What an OBJ holds beyond its surface — materials (`mtllib`, `usemtl`) and normals (`vn`) — is
// carried into its atlas, so that unwrapping a user's model does not strip it: each atlas face
// takes the material of the face record it comes from, and each corner the normal its record gave
// that corner (found by position among the record's corners, which a triangulation, a flip or a
// vertex split does not change).

#include "apps/pipeline/pipeline.hpp"
#include "core/mesh_io.hpp"

namespace fa {

//! Fills atlas.material_libraries, materials, face_material, normals and normal_faces from
//! soup.obj. Nothing when the soup has neither materials nor normals.
//! \pre atlas.input_face names records of `soup` (every face of the atlas is a face of the file).
void carry_obj_attributes(const PolygonSoup& soup, Atlas& atlas);

}  // namespace fa
