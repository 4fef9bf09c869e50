// SPDX-License-Identifier: MIT
#pragma once
/// Umbrella header: everything a model needs.

#include "version.hpp"
#include "math/vector.hpp"
#include "concepts.hpp"
#include "kinematics/axial.hpp"
#include "kinematics/slip.hpp"
#include "kinematics/angular.hpp"
#include "laws/linear.hpp"
#include "damping/none.hpp"
#include "damping/particle_viscous.hpp"
#include "damping/spring_dashpot.hpp"
#include "damping/mass_proportional.hpp"
#include "integrators/central_difference.hpp"
#include "integrators/velocity_verlet.hpp"
#include "model/particles.hpp"
#include "model/spring_store.hpp"
#include "model/events.hpp"
#include "model/model.hpp"
