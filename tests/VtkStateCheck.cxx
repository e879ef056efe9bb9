// SPDX-License-Identifier: BSD-3-Clause
// Fails the running pass test whenever VTK reports that its cached OpenGL state no longer matches
// the driver's, or an OpenGL error. The pass sets some GL state behind vtkOpenGLState's back and
// must leave it as VTK's record says; a VTK that checks its state after every call (Debian's
// ParaView build does: VTK_REPORT_OPENGL_ERRORS) reports a mismatch only as a warning, which a
// test would otherwise pass over.
#include "VtkStateCheck.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cstring>

namespace
{
// What ScopedVtkOwnGlErrors says the OpenGL errors come from, or null.
const char* VtkOwnErrorOrigin = nullptr;

class vtkStateCheckOutputWindow : public vtkOutputWindow
{
public:
  static vtkStateCheckOutputWindow* New();
  vtkTypeMacro(vtkStateCheckOutputWindow, vtkOutputWindow);

  void SetForward(vtkOutputWindow* forward) { this->Forward = forward; }

  void DisplayText(const char* text) override
  {
    // Within a ScopedVtkOwnGlErrors, GL errors still fail where the pass reports them.
    const bool glError = text != nullptr && std::strstr(text, "OpenGL errors detected") != nullptr;
    // The pass's own reports name it before any call stack VTK appends (which names the pass
    // whenever it drives VTK's steps).
    const char* pass = text != nullptr ? std::strstr(text, "vtkTableShadingPass") : nullptr;
    const char* stack = text != nullptr ? std::strstr(text, "stack trace") : nullptr;
    const bool passes = pass != nullptr && (stack == nullptr || pass < stack);
    if (text != nullptr &&
      (std::strstr(text, "Error in cache state") != nullptr ||
        (glError && (VtkOwnErrorOrigin == nullptr || passes))))
    {
      ADD_FAILURE() << "VTK reported: " << text;
    }
    if (this->Forward != nullptr)
    {
      this->Forward->DisplayText(text);
    }
  }

private:
  vtkSmartPointer<vtkOutputWindow> Forward;
};
vtkStandardNewMacro(vtkStateCheckOutputWindow);

class VtkStateCheckEnvironment : public ::testing::Environment
{
public:
  void SetUp() override
  {
    vtkNew<vtkStateCheckOutputWindow> window;
    window->SetForward(vtkOutputWindow::GetInstance());
    vtkOutputWindow::SetInstance(window);
  }
};

const auto* const Registered = ::testing::AddGlobalTestEnvironment(new VtkStateCheckEnvironment);
} // namespace

namespace tableshade::test
{
ScopedVtkOwnGlErrors::ScopedVtkOwnGlErrors(const char* origin)
  : Previous(VtkOwnErrorOrigin)
{
  VtkOwnErrorOrigin = origin;
}

ScopedVtkOwnGlErrors::~ScopedVtkOwnGlErrors()
{
  VtkOwnErrorOrigin = this->Previous;
}
} // namespace tableshade::test
