// SPDX-License-Identifier: Apache-2.0
// A face that goes around the planning layer, which the layer check must refuse: cli may include
// only planning/, util/ and server/.
#include "io/product_json.hpp"
