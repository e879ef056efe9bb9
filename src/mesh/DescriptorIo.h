// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_DESCRIPTOR_IO_H
#define TABLESHADE_MESH_DESCRIPTOR_IO_H

#include <cstddef>
#include <string>

namespace tableshade::mesh
{

/// Writes all `size` bytes to `fd`, retrying partial and interrupted writes; false on an error.
bool WriteAll(int fd, const void* data, size_t size);

/// Reads exactly `size` bytes from `fd`; false where it ends or fails first.
bool ReadExactly(int fd, void* data, size_t size);

/// Reads `fd` to its end.
std::string ReadToEnd(int fd);

} // namespace tableshade::mesh

#endif
