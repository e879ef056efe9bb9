// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_COVERED_COLUMNS_H
#define TABLESHADE_COVERED_COLUMNS_H

#include "FrameBuffer.h"
#include "PixelRect.h"

namespace tableshade
{

/// The part of `rect` (clipped to the frame) between the first and the last column in which
/// any of its rows holds a pixel covered in the frame's flags (GBufferPacking.h); empty when
/// none is. Only the flags are read: the surface words a band needs, once its flags are in.
PixelRect CoveredColumns(const FrameBuffer& frame, const PixelRect& rect);

} // namespace tableshade

#endif
