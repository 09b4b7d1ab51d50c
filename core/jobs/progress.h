// progress.h: how far a long piece of work has come, and a request to stop it, shared between
// the thread doing the work and the one showing it.
//
// Touches nothing: two atomics. The worker reports a fraction (0..1, never going back) and
// looks at cancelled() at points a tenth of a second or less apart, where it throws
// Cancelled; the UI thread reads fraction() and calls cancel(). Code that takes a Progress*
// accepts nullptr (nothing reported, never cancelled).
#pragma once

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace gt {

// Thrown by work that saw its cancel request; it has changed nothing it was not given.
struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("cancelled") {}
};

class Progress {
  public:
    // The fraction done; a value below the last one reported is ignored.
    void report(double fraction) {
        fraction = std::clamp(fraction, 0.0, 1.0);
        double seen = fraction_.load(std::memory_order_relaxed);
        while (fraction > seen && !fraction_.compare_exchange_weak(seen, fraction, std::memory_order_relaxed)) {
        }
    }
    double fraction() const { return fraction_.load(std::memory_order_relaxed); }
    void cancel() { cancel_.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }
    // Throws Cancelled when a cancel was asked for.
    void check() const {
        if (cancelled()) throw Cancelled();
    }

  private:
    std::atomic<double> fraction_{0};
    std::atomic<bool> cancel_{false};
};

// A phase of a job as a span of the whole: report(0.5) halfway through the phase [a, b] is
// a + (b - a) / 2 of the whole. Null-safe, as Progress* parameters are.
class ProgressSpan {
  public:
    ProgressSpan(Progress* p, double from, double to) : p_(p), from_(from), to_(to) {}
    void report(double f) const {
        if (p_) p_->report(from_ + (to_ - from_) * std::clamp(f, 0.0, 1.0));
    }
    void check() const {
        if (p_) p_->check();
    }
    // report(), then check(): one call at each step of a loop.
    void step(double f) const {
        report(f);
        check();
    }
    Progress* progress() const { return p_; }
    // The part [a, b] of this span (fractions of it).
    ProgressSpan sub(double a, double b) const {
        return ProgressSpan(p_, from_ + (to_ - from_) * a, from_ + (to_ - from_) * b);
    }

  private:
    Progress* p_;
    double from_, to_;
};

}  // namespace gt
