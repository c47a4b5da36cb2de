// SPDX-License-Identifier: Apache-2.0
#include "model/product.hpp"

namespace asmplan {

std::string_view to_string(PartType t) {
    return t == PartType::Functional ? "functional" : "fastener";
}

std::string_view to_string(SubassemblyKind k) {
    switch (k) {
        case SubassemblyKind::Axial: return "axial";
        case SubassemblyKind::Radial: return "radial";
        case SubassemblyKind::Unspecified: break;
    }
    return "";
}

}  // namespace asmplan
