// hunt's public API in one include: worlds (load_world), episodes (Episode, write_run), the
// strategy interfaces and views, and the run-time strategy registry. docs/library.md.
#pragma once

#include "hunt/agent_body.h"
#include "hunt/check_world.h"
#include "hunt/decision.h"
#include "hunt/episode.h"
#include "hunt/episode_result.h"
#include "hunt/geometry.h"
#include "hunt/motion.h"
#include "hunt/observation.h"
#include "hunt/problem.h"
#include "hunt/randomize.h"
#include "hunt/recorder.h"
#include "hunt/registry.h"
#include "hunt/rng.h"
#include "hunt/sensing.h"
#include "hunt/sim_state.h"
#include "hunt/strategy.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world.h"
#include "hunt/world_loader.h"
#include "hunt/world_spec.h"
