// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_CLI_REPORT_COMMAND_H
#define TABLESHADE_CLI_REPORT_COMMAND_H

namespace tableshade::cli
{

/// `tableshade report DIR -o report.html`: one self-contained HTML page of the image tests
/// whose results (the .result files tableshade_add_image_test leaves) lie under DIR: each test's
/// image, baseline and heatmap inlined, its figures, pass or fail, failures first.
int RunReport(int argc, char** argv, int first);

} // namespace tableshade::cli

#endif
