// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_DISPLAY_CHECK_H
#define TABLESHADE_CLI_DISPLAY_CHECK_H

namespace tableshade::cli
{

/// Throws a one-line UsageError, naming DISPLAY and what to do, where VTK renders through X
/// (offscreen too) and no X server answers: VTK itself aborts then, without a word.
void CheckDisplay();

} // namespace tableshade::cli

#endif
