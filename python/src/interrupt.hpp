// Ctrl-C during a long call. Python runs its signal handlers on the main thread only, between
// bytecodes, so a call that released the GIL until its work ended would hold a KeyboardInterrupt
// until then. Here the work runs on a thread of its own while the calling thread waits for it and
// checks for signals between waits.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <stop_token>

namespace screwik::python {

// Runs work() on a new thread; called with the GIL held, which is released while waiting (the
// work may take it: hooks, progress). Every 50 ms the calling thread takes the GIL and runs the
// pending signal handlers (PyErr_CheckSignals). When one raises (KeyboardInterrupt), `stop` is
// requested, the work waited for (each solve in progress ends within one iteration, with status
// stopped) and that exception raised. Otherwise an exception thrown by work() is rethrown here.
void run_interruptible(std::stop_source& stop, const std::function<void()>& work);

}  // namespace screwik::python
