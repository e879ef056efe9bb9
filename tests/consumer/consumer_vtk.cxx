// SPDX-License-Identifier: BSD-3-Clause
#include <vtkNew.h>
#include <vtkTableShadingPass.h>

#include <sstream>

int main()
{
  vtkNew<vtkTableShadingPass> pass;
  pass->SetSpecularModelToReflection();
  std::ostringstream printed;
  pass->Print(printed);
  return printed.str().find("SpecularModel: Reflection") != std::string::npos ? 0 : 1;
}
