#pragma once
// The plugin ABI version. A module records the value it was compiled with; the
// loader refuses a module whose value differs from its own. Bump it whenever a
// plugin interface or a type plugins exchange changes layout (2: castRing takes
// a core::RayRing; the grid's per-view arrays changed; 3: Sensor::bind; 6: open::AgentSettings
// carries its origin; 7: actuators, and controllers see only their agent's
// devices: ControlContext without World or WorldPlugin, Sensor::bind(BindContext); 8: group controllers, devices as fields; 9: code parameters, GroupContext::scripts; 10: PluginState indexed by key). The line below is read
// by the install step: keep it a bare number.
#ifndef VES_PLUGIN_ABI
#define VES_PLUGIN_ABI 10
#endif
