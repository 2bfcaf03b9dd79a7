#include "mechanics/model.hpp"

namespace trussmorph::mechanics {

int Member::squaredLength() const {
  const int dx = b.x - a.x;
  const int dy = b.y - a.y;
  const int dz = b.z - a.z;
  return dx * dx + dy * dy + dz * dz;
}

std::optional<Model> modelFromString(std::string_view name) {
  if (name == "frame") return Model::frame;
  if (name == "pin") return Model::pin;
  return std::nullopt;
}

std::string_view toString(Model model) { return model == Model::frame ? "frame" : "pin"; }

}  // namespace trussmorph::mechanics
