// Every key of a bridge config (configs/bridge/*.yaml), declared once with
// its range, unit and help (common/config_fields.h): ParseBridgeConfig
// reads with these bindings, ValidateBridgeConfig checks these ranges and
// docs/config.md lists them.
#ifndef T2M_HW_BRIDGE_FIELDS_H_
#define T2M_HW_BRIDGE_FIELDS_H_

#include "common/config_fields.h"
#include "hw/bridge_config.h"

namespace t2m::hw {

const common::ConfigFields<BridgeConfig>& BridgeFields();

}  // namespace t2m::hw

#endif  // T2M_HW_BRIDGE_FIELDS_H_
