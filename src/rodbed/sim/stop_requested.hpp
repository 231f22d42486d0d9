// How a driver learns that it should stop (e.g. after SIGINT/SIGTERM).
#pragma once

#include <functional>

namespace rodbed {

// Polled by a driver at the points where it can stop: true asks it to stop there.
using StopRequested = std::function<bool()>;

}  // namespace rodbed
