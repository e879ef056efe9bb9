// SPDX-License-Identifier: BSD-3-Clause
#ifndef TABLESHADE_ROW_GATE_H
#define TABLESHADE_ROW_GATE_H

#include <condition_variable>
#include <mutex>

namespace tableshade
{

/**
 * The rows of a frame that one thread has made ready for others, counted from row 0 up: the
 * read-back opens each band of the G-buffer as it arrives, so that other threads can shade it
 * while the next one is read.
 */
class RowGate
{
public:
  /// No row is open.
  void Close();
  /// Rows below `end` are ready; a gate never closes rows by opening.
  void Open(int end);
  /// Every row is ready.
  void OpenAll();
  /// Returns once the rows below `end` are ready.
  void Wait(int end);

private:
  std::mutex Mutex_;
  std::condition_variable Opened_;
  int End_ = 0;
};

} // namespace tableshade

#endif
