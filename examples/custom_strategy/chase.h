// The team strategy "chase": every robot heads for the evader while some robot sees it, else
// wanders. register_chase() adds it to hunt's registry (include/hunt/registry.h).
#pragma once

void register_chase();
