#include "ves/plugin/plugin.h"

namespace ves::plugin {
// Out of line so the vtable and type info live in one library, which lets
// dynamic_cast work across modules.
Plugin::~Plugin() = default;
}  // namespace ves::plugin
