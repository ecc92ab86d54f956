#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/paper.hpp>

namespace omnitraj {

PaperScenario paper_scenario(int number) {
  PaperScenario s;
  s.number = number;
  Problem& p = s.problem;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 3.0;
  p.vmax = 1.0;
  p.amax = 1.5;
  s.published_x.resize(5);
  s.published_y.resize(5);
  if (number == 1) {
    p.obstacles = {{0.3, 0.4, 0.1}, {0.6, 0.5, 0.1}, {0.7, 0.75, 0.1}};
    s.published_x << 0.0, 0.0, 0.0336, 0.1257, -0.0333;
    s.published_y << 0.0, 0.0, 0.4836, -0.1743, 0.0167;
  } else if (number == 2) {
    p.obstacles = {{0.2, 0.3, 0.1}, {0.4, 0.35, 0.1}, {0.65, 0.55, 0.1}, {0.7, 0.8, 0.1}};
    s.published_x << 0.0, 0.0, -0.0141, 0.1575, -0.0386;
    s.published_y << 0.0, 0.0, 0.5781, -0.2373, 0.0272;
  } else {
    detail::reject("number", "the paper has scenarios 1 and 2");
  }
  return s;
}

}  // namespace omnitraj
