// SPDX-License-Identifier: MIT
#pragma once

/// Everything in edem/io at once, for examples and tools that write several kinds of output.
#include "edem/io/atomic_file.hpp"
#include "edem/io/checkpoint.hpp"
#include "edem/io/csv.hpp"
#include "edem/io/ground_motion.hpp"
#include "edem/io/json.hpp"
#include "edem/io/svg.hpp"
#include "edem/io/vtk.hpp"
