#include "accuracy_worker.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gl.hpp"

namespace lightlab {

AccuracyWorker::~AccuracyWorker() {
  m_cancel = true;
  if (m_thread.joinable()) m_thread.join();
  if (m_context) glfwDestroyWindow(m_context);
}

bool AccuracyWorker::start(std::shared_ptr<const Scene> scene, const Settings& settings,
                           AccuracyOptions options, std::string& error) {
  if (busy()) {
    error = "a measurement is already running";
    return false;
  }
  if (!m_context) {
    // GLFW creates windows only on the main thread; the worker only makes this one's context current.
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
    m_context = glfwCreateWindow(16, 16, "LightLab measure", nullptr, nullptr);
    glfwDefaultWindowHints();
    if (!m_context) {
      error = "cannot create an OpenGL context to measure in";
      return false;
    }
  }
  m_cancel = false;
  m_done = false;
  m_progress = 0.0f;
  m_result = Result{};
  options.onProgress = [this](float f) {
    m_progress = f;
    if (m_wake) m_wake();  // the main loop shows it
  };
  options.cancel = &m_cancel;
  m_thread = std::thread(&AccuracyWorker::run, this, std::move(scene), settings, std::move(options));
  return true;
}

void AccuracyWorker::run(std::shared_ptr<const Scene> scene, Settings settings, AccuracyOptions options) {
  glfwMakeContextCurrent(m_context);
  try {
    m_result.report = measureAccuracyFor(*scene, settings, options);
  } catch (const MeasureCancelled&) {
    m_result.cancelled = true;
  } catch (const std::exception& e) {
    m_result.error = e.what();
  }
  // A measurement that ignored the request still ends as cancelled: the user asked not to see it.
  if (m_cancel) m_result.cancelled = true;
  glFinish();
  glfwMakeContextCurrent(nullptr);
  m_done = true;
  if (m_wake) m_wake();
}

std::optional<AccuracyWorker::Result> AccuracyWorker::take() {
  if (!m_thread.joinable() || !m_done) return std::nullopt;
  m_thread.join();
  return std::move(m_result);
}

}  // namespace lightlab
