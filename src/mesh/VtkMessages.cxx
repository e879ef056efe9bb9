// SPDX-License-Identifier: BSD-3-Clause
#include "VtkMessages.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkOutputWindow.h>
#include <vtkStringOutputWindow.h>

#include <algorithm>

namespace tableshade::mesh
{

std::string MessageText(std::string text)
{
  const std::size_t firstEnd = text.find('\n');
  if (firstEnd != std::string::npos && text.rfind(", line ", firstEnd) != std::string::npos)
  {
    text.erase(0, firstEnd + 1);
    const std::size_t origin = text.find(" (0x");
    const std::size_t reason = text.find("): ");
    if (origin != std::string::npos && reason != std::string::npos && origin < reason &&
      text.find_first_of(" \n") == origin)
    {
      text.erase(0, reason + 3);
    }
  }
  std::replace(text.begin(), text.end(), '\n', ' ');
  const std::size_t last = text.find_last_not_of(' ');
  text.erase(last == std::string::npos ? 0 : last + 1);
  return text;
}

ScopedOutputCapture::ScopedOutputCapture()
  : Previous(vtkOutputWindow::GetInstance())
  , PreviousVerbosity(vtkLogger::GetCurrentVerbosityCutoff())
{
  vtkOutputWindow::SetInstance(this->Capture);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

ScopedOutputCapture::~ScopedOutputCapture()
{
  vtkLogger::SetStderrVerbosity(this->PreviousVerbosity);
  vtkOutputWindow::SetInstance(this->Previous);
}

std::vector<std::string> ScopedOutputCapture::Messages()
{
  std::vector<std::string> messages;
  const std::string text = this->Capture->GetOutput();
  for (std::size_t start = 0; start < text.size();)
  {
    const std::size_t end = std::min(text.find("\n\n", start), text.size());
    const std::string message = MessageText(text.substr(start, end - start));
    if (!message.empty())
    {
      messages.push_back(message);
    }
    start = end + 2;
  }
  return messages;
}

ErrorCatcher::ErrorCatcher()
{
  this->command->SetClientData(this);
  this->command->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<ErrorCatcher*>(clientData);
      if (self->message.empty() && callData != nullptr)
      {
        self->message = MessageText(static_cast<const char*>(callData));
      }
    });
}

ErrorCatcher::~ErrorCatcher() = default;

void ErrorCatcher::Watch(vtkAlgorithm* algorithm)
{
  this->Watch(static_cast<vtkObject*>(algorithm));
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->command);
}

void ErrorCatcher::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->command);
}

} // namespace tableshade::mesh
