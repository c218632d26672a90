#pragma once
// Shortcutting of a raw path whose timing has waits (waiting allowed): the path
// is a geometric guide that fastest_timing (wait_timing.hpp) times, so a change
// is judged on the whole path: it is kept when its new segments are clear of
// obstacles (and, for an agent that turns, its new corners), the angle rule of
// path_shortcut.hpp holds, and the changed path can still be timed with an
// arrival no later than before (a shortcut may remove a wait only when the
// result is still clear, and may add one when the shorter way pays for it).
//
// Guarantee: given a path that can be timed, the result can be timed, has the
// same end points, and arrives no later; the angle rule never gets worse.

#include <cstddef>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"

#include "motion_validator.hpp"
#include "wait_timing.hpp"

namespace cecbs {

// Vertex elimination until no vertex can go, then settings.shortcut_tries
// random shortcuts between two arc-length positions (two uniform01 draws from
// `rng` each), then elimination again, then, for a disk agent, up to
// settings.corner_cut_passes passes of corner cutting (path_shortcut.hpp's cut,
// kept when the path is timed no later), each followed by elimination. Bodies
// with a heading get no cuts: each cut's timing checks the real shapes against
// every constraint, 12 bisection steps per vertex, which costs box robots far
// more time than it saves them in cost (data/experiments/README.md, section
// 15). `free` checks obstacles (its
// constraints are not used); `timing` times the candidates. Checks `stop`
// between changes and returns what it has when it fires.
std::vector<Vec2> shortcut_timed_path(const std::vector<Vec2>& path, const MotionValidator& free,
                                      const WaitTiming& timing, const LowLevelSettings& settings, Rng& rng,
                                      const TerminationCondition& stop);

}  // namespace cecbs
