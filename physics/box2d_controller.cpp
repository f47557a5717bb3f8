// The tracking law is inline in box2d_controller.hpp (called three times per vehicle and physics step).
#include "physics/box2d_controller.hpp"
