// Records every error and warning VTK prints while it is alive, so tests can assert on them.
#ifndef TxkMessageCatcher_h
#define TxkMessageCatcher_h

#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class TxkMessageCatcher
{
public:
  TxkMessageCatcher();
  ~TxkMessageCatcher();
  TxkMessageCatcher(const TxkMessageCatcher&) = delete;
  TxkMessageCatcher& operator=(const TxkMessageCatcher&) = delete;

  const std::vector<std::string>& Errors() const;
  const std::vector<std::string>& Warnings() const;
  // The errors joined by newlines, for test failure messages.
  std::string AllErrors() const;
  void Clear();

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Window;
};

#endif
