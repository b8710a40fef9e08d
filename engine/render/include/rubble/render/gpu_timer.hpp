#pragma once
// GpuTimer: the GPU cost of a pass. On a real GPU a GL_TIME_ELAPSED timer query; on a software
// rasteriser (llvmpipe) glFinish-fenced CPU time, because there the timer queries do not match
// the work (seen here: the first query returned an absolute timestamp, and GL_TIMESTAMP
// differences were 0.1-0.2 ms for 11 ms of fenced work). Every report names the method.

#include <cstdint>

namespace rubble::render {

class GlContext;

enum class TimingMethod { FinishFenced, TimerQuery };

// "glFinish-fenced CPU time" or "GL_TIME_ELAPSED timer query".
const char* timing_method_name(TimingMethod method);
// Timer queries on hardware, glFinish fencing on software renderers.
TimingMethod timing_method_for(const GlContext& context);

class GpuTimer {
 public:
  explicit GpuTimer(TimingMethod method);
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  TimingMethod method() const { return method_; }
  void begin();
  // Waits for the pass to finish and returns its time in milliseconds.
  double end_ms();

 private:
  TimingMethod method_;
  std::uint32_t query_ = 0;
  std::int64_t start_ns_ = 0;
};

}  // namespace rubble::render
