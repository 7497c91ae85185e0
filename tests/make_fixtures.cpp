// Regenerates the fixtures under data/fixtures/ that the project draws itself: the demo portrait
// sketch and the demo face photo.
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "tests/support/synthetic_photos.hpp"
#include "tests/support/synthetic_sketches.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "data/fixtures";
  for (const auto& [name, image] :
       {std::pair<std::string, cv::Mat>{"demo_portrait.png", aisketch::testing::synthetic_portrait()},
        std::pair<std::string, cv::Mat>{"demo_face.jpg", aisketch::testing::synthetic_face().photo}}) {
    const std::string path = dir + "/" + name;
    if (!cv::imwrite(path, image)) {
      std::cerr << "error: cannot write " << path << "\n";
      return 1;
    }
    std::cout << "wrote " << path << "\n";
  }
  return 0;
}
