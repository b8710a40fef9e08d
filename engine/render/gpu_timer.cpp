#include "rubble/render/gpu_timer.hpp"

#include "gl.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/render/gl_context.hpp"

namespace rubble::render {

const char* timing_method_name(TimingMethod method) {
  return method == TimingMethod::FinishFenced ? "glFinish-fenced CPU time" : "GL_TIME_ELAPSED timer query";
}

TimingMethod timing_method_for(const GlContext& context) {
  return context.is_software() ? TimingMethod::FinishFenced : TimingMethod::TimerQuery;
}

GpuTimer::GpuTimer(TimingMethod method) : method_(method) {
  if (method_ == TimingMethod::TimerQuery) glCreateQueries(GL_TIME_ELAPSED, 1, &query_);
}

GpuTimer::~GpuTimer() {
  if (query_ != 0) glDeleteQueries(1, &query_);
}

void GpuTimer::begin() {
  if (method_ == TimingMethod::TimerQuery) {
    glBeginQuery(GL_TIME_ELAPSED, query_);
  } else {
    glFinish();  // earlier work must not be billed to this pass
    start_ns_ = static_cast<std::int64_t>(now_ns());
  }
}

double GpuTimer::end_ms() {
  if (method_ == TimingMethod::TimerQuery) {
    glEndQuery(GL_TIME_ELAPSED);
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
    return double(ns) * 1e-6;
  }
  glFinish();
  return double(static_cast<std::int64_t>(now_ns()) - start_ns_) * 1e-6;
}

}  // namespace rubble::render
