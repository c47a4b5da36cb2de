// SPDX-License-Identifier: Apache-2.0
// An upward include the layer check must refuse: model may not include planning.
#pragma once
#include "planning/planner.hpp"
