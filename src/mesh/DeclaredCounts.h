// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_DECLARED_COUNTS_H
#define TABLESHADE_MESH_DECLARED_COUNTS_H

#include <string>

namespace tableshade::mesh
{

/**
 * Refuses a VTK file whose header declares more points, cells or values than its size could
 * hold, with a one-line InputError: VTK's readers allocate what a header declares before they
 * read, and the process aborts where that fails (1e11 points declared in a 500-byte file).
 * Legacy files hold at least a byte a value (a bit array 8 values a byte), so their counts may
 * reach 8 times the size; XML ones 1100 times it uncompressed, 8 x 1040 with zlib or LZ4 and
 * 8 x 7500 with LZMA or another compressor (a bit array's 8 values a byte, at each
 * compressor's largest ratio). Legacy cell blocks before version 5.1 are walked too: each cell's
 * point count must fit its block. A compressed XML array's header must not declare more blocks than
 * the bytes after it could list: VTK's parser sizes the list from it before reading it.
 */
void CheckDeclaredCounts(const std::string& path, bool xml);

} // namespace tableshade::mesh

#endif
