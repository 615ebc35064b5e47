#pragma once
// The scene file's "hud" block: the parametric head-up display (hud/hud_params.h names the
// keys). Internal to the scene-file parser.
#include <functional>
#include <string>

#include "imphoton/hud/hud_params.h"
#include "imphoton/scenefile/json_node.h"

namespace imphoton::scenefile::detail {

/// `resolve` turns a path in the file into one relative to the current folder.
hud::HudParams parseHudBlock(Node n, const std::function<std::string(const std::string&)>& resolve);

}  // namespace imphoton::scenefile::detail
