// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_PLY_CHECK_H
#define TABLESHADE_MESH_PLY_CHECK_H

#include <string>

namespace tableshade::mesh
{

/**
 * Walks the body of the PLY file at `path` as its header lays it out, binary or ASCII, and throws
 * InputError with a one-line reason where it does not fit: a missing or unknown header, a
 * property type PLY does not have, a body that ends early, a list longer than what holds it.
 * VTK's PLY reader reads past the end of such files: it crashed, aborted on an assertion or
 * tried to allocate billions of items.
 */
void CheckPlyFile(const std::string& path);

} // namespace tableshade::mesh

#endif
