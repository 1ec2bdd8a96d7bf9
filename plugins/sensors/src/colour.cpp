#include "colour.h"

#include <sstream>
#include <stdexcept>

namespace ves::plugins::sensors {

core::Colour parseColour(const std::string& text) {
  if (text == "white") return {1, 1, 1, 1};
  if (text == "dark-grey") return {0.2f, 0.2f, 0.2f, 1};
  if (text == "grey") return {0.55f, 0.55f, 0.6f, 1};
  if (text == "red") return {1, 0, 0, 1};
  std::stringstream ss(text);
  core::Colour c;
  char comma1 = 0, comma2 = 0;
  if (ss >> c.r >> comma1 >> c.g >> comma2 >> c.b && comma1 == ',' && comma2 == ',' && ss.eof() && c.r >= 0 &&
      c.r <= 1 && c.g >= 0 && c.g <= 1 && c.b >= 0 && c.b <= 1)
    return c;
  throw std::invalid_argument("colour '" + text + "' is not white, dark-grey, grey, red or r,g,b in [0,1]");
}

}  // namespace ves::plugins::sensors
