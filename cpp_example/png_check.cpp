// SPDX-License-Identifier: MIT OR Apache-2.0
// Checks a screenshot: that it is not blank (enough pixels differ from the
// background colour, taken from the top-left corner, and some have the
// skeleton's colours: the clavicle's orange, the humerus's green), and with
// --panels N --top T that nothing drawn touches the edges of the N side-by-side
// panels below the T-pixel text band and their labels: every bone stays inside
// its panel.
// Usage: png_check FILE.png [--panels N --top T]
#include <stb/stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char **argv) {
    if (argc != 2 && argc != 6) {
        std::fprintf(stderr, "usage: png_check FILE.png [--panels N --top T]\n");
        return 2;
    }
    int panels = 0, top = 0;
    if (argc == 6) {
        if (std::strcmp(argv[2], "--panels") != 0 || std::strcmp(argv[4], "--top") != 0) {
            std::fprintf(stderr, "usage: png_check FILE.png [--panels N --top T]\n");
            return 2;
        }
        panels = std::atoi(argv[3]);
        top = std::atoi(argv[5]);
    }
    int width = 0, height = 0, channels = 0;
    unsigned char *pixels = stbi_load(argv[1], &width, &height, &channels, 3);
    if (!pixels) {
        std::fprintf(stderr, "png_check: cannot read %s\n", argv[1]);
        return 1;
    }
    const unsigned char background[3] = {pixels[0], pixels[1], pixels[2]};
    auto drawn = [&](int x, int y) {
        const unsigned char *p = pixels + 3 * (static_cast<long>(y) * width + x);
        return std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) > 30;
    };
    long differing = 0, orange = 0, green = 0;
    for (long i = 0; i < static_cast<long>(width) * height; ++i) {
        const unsigned char *p = pixels + 3 * i;
        const int d = std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]);
        if (d > 30) ++differing;
        if (p[0] > 200 && p[1] > 110 && p[1] < 190 && p[2] < 90) ++orange;
        if (p[1] > 180 && p[0] < 120 && p[2] < 140) ++green;
    }
    std::printf("png_check: %dx%d, %ld pixels differ from the background, %ld clavicle-orange, %ld humerus-green\n",
                width, height, differing, orange, green);
    bool ok = differing > 2000 && orange > 50 && green > 50;
    std::printf("png_check: %s\n", ok ? "the skeleton is drawn" : "BLANK or missing segments");
    if (panels > 0) {
        // Border strips 4 pixels wide; the panel's top edge lies below its
        // label (30 pixels under the text band).
        const int strip = 4, label = 30;
        long touching = 0;
        for (int panel = 0; panel < panels; ++panel) {
            const int x0 = panel * width / panels, x1 = (panel + 1) * width / panels - 1;
            const int y0 = top + label, y1 = height - 1;
            for (int y = y0; y <= y1; ++y) {
                for (int x = x0; x <= x1; ++x) {
                    const bool border = x < x0 + strip || x > x1 - strip || y < y0 + strip || y > y1 - strip;
                    if (border && drawn(x, y)) ++touching;
                }
            }
        }
        std::printf("png_check: %ld drawn pixels on the edges of %d panels\n", touching, panels);
        if (touching > 0) {
            std::printf("png_check: a bone leaves its panel\n");
            ok = false;
        }
    }
    stbi_image_free(pixels);
    return ok ? 0 : 1;
}
