#pragma once
// A linear undo/redo history of whole states: one entry per committed edit.
#include <cstddef>
#include <deque>
#include <utility>

namespace lightlab {

/// Keeps past and undone states of `T` (which needs operator==); commits of an unchanged state are
/// ignored, so callers can commit whenever an edit may have finished.
template <typename T>
class UndoHistory {
 public:
  explicit UndoHistory(T initial, std::size_t limit = 256) : m_limit(limit < 2 ? 2 : limit) {
    m_states.push_back(std::move(initial));
  }

  /// Records `state` as the newest step (dropping anything undone) unless it equals the current one.
  bool commit(const T& state) {
    if (state == m_states[m_index]) return false;
    m_states.erase(m_states.begin() + static_cast<std::ptrdiff_t>(m_index) + 1, m_states.end());
    m_states.push_back(state);
    if (m_states.size() > m_limit) m_states.pop_front();
    m_index = m_states.size() - 1;
    return true;
  }

  /// Forgets the history; `state` becomes the only entry (a newly opened document).
  void reset(T state) {
    m_states.clear();
    m_states.push_back(std::move(state));
    m_index = 0;
  }

  bool canUndo() const { return m_index > 0; }
  bool canRedo() const { return m_index + 1 < m_states.size(); }
  /// Steps back (if possible) and returns the state to show.
  const T& undo() {
    if (canUndo()) --m_index;
    return m_states[m_index];
  }
  const T& redo() {
    if (canRedo()) ++m_index;
    return m_states[m_index];
  }
  const T& current() const { return m_states[m_index]; }
  std::size_t size() const { return m_states.size(); }

 private:
  std::deque<T> m_states;
  std::size_t m_index = 0;
  std::size_t m_limit;
};

}  // namespace lightlab
