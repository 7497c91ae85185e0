// Regenerates the fixtures under data/fixtures/ that the project draws itself (the demo portrait).
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "tests/support/synthetic_sketches.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "data/fixtures";
  const std::string path = dir + "/demo_portrait.png";
  if (!cv::imwrite(path, aisketch::testing::synthetic_portrait())) {
    std::cerr << "error: cannot write " << path << "\n";
    return 1;
  }
  std::cout << "wrote " << path << "\n";
  return 0;
}
