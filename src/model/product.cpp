#include "model/product.hpp"

namespace asmplan {

std::string_view to_string(PartType t) {
    return t == PartType::Functional ? "functional" : "fastener";
}

}  // namespace asmplan
