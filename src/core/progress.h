// smap core: progress reporting and cancellation for long computations.
//
// A Progress wraps the caller's smap_progress_fn. Algorithms call report(fraction) at natural
// checkpoints (an iteration, a block of rows); when the callback asks to stop, report throws
// Error(SMAP_ERROR_CANCELLED). sub(begin, end) gives a child that maps its own [0, 1] onto
// [begin, end] of the parent, so nested stages report one monotone fraction to the caller.
#pragma once

#include "core/error.h"

#include <algorithm>

namespace smap {

class Progress {
public:
    Progress() = default;
    Progress(smap_progress_fn fn, void* user) : fn_(fn), user_(user) {}

    void report(double fraction) const {
        if (!fn_) return;
        const double f = begin_ + (end_ - begin_) * std::clamp(fraction, 0.0, 1.0);
        if (fn_(user_, f) != 0) fail(SMAP_ERROR_CANCELLED, "cancelled by the progress callback");
    }

    Progress sub(double begin, double end) const {
        Progress child = *this;
        child.begin_ = begin_ + (end_ - begin_) * begin;
        child.end_ = begin_ + (end_ - begin_) * end;
        return child;
    }

    bool active() const { return fn_ != nullptr; }

private:
    smap_progress_fn fn_ = nullptr;
    void* user_ = nullptr;
    double begin_ = 0.0;
    double end_ = 1.0;
};

}  // namespace smap
