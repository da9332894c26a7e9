#include "TxkMessageCatcher.h"

#include "vtkObjectFactory.h"

namespace
{
class CatchingWindow : public vtkOutputWindow
{
public:
  static CatchingWindow* New();
  vtkTypeMacro(CatchingWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override { this->Errors.emplace_back(text ? text : ""); }
  void DisplayWarningText(const char* text) override { this->Warnings.emplace_back(text ? text : ""); }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Warnings.emplace_back(text ? text : "");
  }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};
vtkStandardNewMacro(CatchingWindow);
} // namespace

TxkMessageCatcher::TxkMessageCatcher()
  : Previous(vtkOutputWindow::GetInstance())
  , Window(vtkSmartPointer<CatchingWindow>::New())
{
  vtkOutputWindow::SetInstance(this->Window);
}

TxkMessageCatcher::~TxkMessageCatcher()
{
  vtkOutputWindow::SetInstance(this->Previous);
}

const std::vector<std::string>& TxkMessageCatcher::Errors() const
{
  return static_cast<CatchingWindow*>(this->Window.Get())->Errors;
}

const std::vector<std::string>& TxkMessageCatcher::Warnings() const
{
  return static_cast<CatchingWindow*>(this->Window.Get())->Warnings;
}

std::string TxkMessageCatcher::AllErrors() const
{
  std::string all;
  for (const auto& e : this->Errors())
  {
    all += e + "\n";
  }
  return all;
}

void TxkMessageCatcher::Clear()
{
  auto* window = static_cast<CatchingWindow*>(this->Window.Get());
  window->Errors.clear();
  window->Warnings.clear();
}
