// Checks that a screenshot is not blank: enough pixels differ from the
// background colour (taken from the top-left corner) and some of them have the
// skeleton's colours (the clavicle's orange, the humerus's green).
// Usage: png_check FILE.png
#include <stb/stb_image.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: png_check FILE.png\n");
        return 2;
    }
    int width = 0, height = 0, channels = 0;
    unsigned char *pixels = stbi_load(argv[1], &width, &height, &channels, 3);
    if (!pixels) {
        std::fprintf(stderr, "png_check: cannot read %s\n", argv[1]);
        return 1;
    }
    const unsigned char *background = pixels;
    long differing = 0, orange = 0, green = 0;
    for (long i = 0; i < static_cast<long>(width) * height; ++i) {
        const unsigned char *p = pixels + 3 * i;
        const int d = std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]);
        if (d > 30) ++differing;
        if (p[0] > 200 && p[1] > 110 && p[1] < 190 && p[2] < 90) ++orange;
        if (p[1] > 180 && p[0] < 120 && p[2] < 140) ++green;
    }
    stbi_image_free(pixels);
    std::printf("png_check: %dx%d, %ld pixels differ from the background, %ld clavicle-orange, %ld humerus-green\n",
                width, height, differing, orange, green);
    const bool ok = differing > 2000 && orange > 50 && green > 50;
    std::printf("png_check: %s\n", ok ? "the skeleton is drawn" : "BLANK or missing segments");
    return ok ? 0 : 1;
}
