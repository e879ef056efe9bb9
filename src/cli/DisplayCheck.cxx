// SPDX-License-Identifier: BSD-3-Clause
#include "DisplayCheck.h"

#include "Arguments.h"

#include <vtkRenderingOpenGLConfigure.h>

#if defined(VTK_USE_X) && defined(TABLESHADE_HAVE_X11)
#include <X11/Xlib.h>
#endif

#include <cstdlib>
#include <string>

namespace tableshade::cli
{

void CheckDisplay()
{
#if defined(VTK_USE_X) && defined(TABLESHADE_HAVE_X11)
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0')
  {
    throw UsageError("no X display: DISPLAY is not set, and VTK renders through X here, "
                     "offscreen too (run the command under xvfb-run -a)");
  }
  Display* display = XOpenDisplay(nullptr);
  if (display == nullptr)
  {
    throw UsageError(std::string("cannot connect to the X display '") + name +
      "' (DISPLAY): start that X server, or run the command under xvfb-run -a");
  }
  XCloseDisplay(display);
#endif
}

} // namespace tableshade::cli
