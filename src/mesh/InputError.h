// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_MESH_INPUT_ERROR_H
#define TABLESHADE_MESH_INPUT_ERROR_H

#include <stdexcept>

namespace tableshade::mesh
{

/// An input file that cannot be read: a one-line reason, which the command line reports as
/// "tableshade: <what>" with exit code 2, as it does its usage errors.
struct InputError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

} // namespace tableshade::mesh

#endif
