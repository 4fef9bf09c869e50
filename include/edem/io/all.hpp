// SPDX-License-Identifier: MIT
#pragma once

/// Everything in edem/io at once, for programs that read and write several kinds of files.
#include "edem/io/atomic_file.hpp"
#include "edem/io/checkpoint.hpp"
#include "edem/io/csv.hpp"
#include "edem/io/ground_motion.hpp"
#include "edem/io/model_vtk.hpp"
#include "edem/io/vtk.hpp"
