// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_OBJ_CHECK_H
#define TABLESHADE_MESH_OBJ_CHECK_H

#include <string>

namespace tableshade::mesh
{

/**
 * Checks that every face, line and point of the OBJ file at `path` names vertices, texture
 * coordinates and normals the file has (1-based, or negative: counted back from the last one
 * defined before the line), each an integer, every reference of one line in the same form ("v",
 * "v/vt", "v//vn" or "v/vt/vn"); throws InputError with the line where one does not.
 * vtkOBJReader indexes its texture coordinates and normals with them unchecked: it crashed on
 * "f 1//1 2//1 3/1e30/1".
 */
void CheckObjFile(const std::string& path);

} // namespace tableshade::mesh

#endif
