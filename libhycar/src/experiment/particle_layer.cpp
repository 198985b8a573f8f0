#include "hycar/experiment/particle_layer.h"

#include <utility>

namespace hycar::experiment {

simrob3d::FigureLayer particle_layer(std::vector<mrpt::math::TPoint2D> particles) {
  simrob3d::FigureLayer layer;
  layer.cells = std::move(particles);
  layer.cell_size = 0.01;
  layer.bgr[0] = 230;
  layer.bgr[1] = 130;
  layer.bgr[2] = 230;
  return layer;
}

}  // namespace hycar::experiment
