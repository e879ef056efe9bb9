// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_PRINTABLE_TEXT_H
#define TABLESHADE_MESH_PRINTABLE_TEXT_H

#include <cstddef>
#include <string>

namespace tableshade::mesh
{

/// `text` as one line safe for a terminal: control bytes and bytes that are not UTF-8 escaped
/// as \xNN, and cut after `limit` bytes with the length it had. Every message the command prints
/// passes through it: readers quote file bytes in theirs (a 300 KB line with escape sequences
/// came out whole).
std::string PrintableLine(const std::string& text, std::size_t limit = 400);

} // namespace tableshade::mesh

#endif
