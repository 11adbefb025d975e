// vizir_image_diff A.png B.png [THRESHOLD]: prints "size AxB CxD mean_abs M fraction_over F"
// (image_compare.hpp; threshold per channel, default 48). Exit 0 when both load, 1 otherwise.
#include <QImage>
#include <cstdio>
#include <cstdlib>

#include "tests/ui/image_compare.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: vizir_image_diff A.png B.png [THRESHOLD]\n");
    return 1;
  }
  QImage a, b;
  if (!a.load(QString::fromLocal8Bit(argv[1])) || !b.load(QString::fromLocal8Bit(argv[2]))) {
    std::fprintf(stderr, "vizir_image_diff: cannot read %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  const int threshold = argc == 4 ? std::atoi(argv[3]) : 48;
  const auto d = vizir::ui::test::compareImages(a, b, threshold);
  std::printf("size %dx%d %dx%d mean_abs %.4f fraction_over %.6f\n", a.width(), a.height(),
              b.width(), b.height(), d.meanAbs, d.fractionOver);
  return 0;
}
