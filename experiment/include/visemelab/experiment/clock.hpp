// The experiment's clocks are the project's one clock (visemelab/common/clock.hpp): this header
// stays only for the trial store and the runner, which include it by this name.
#pragma once
#include "visemelab/common/clock.hpp"
