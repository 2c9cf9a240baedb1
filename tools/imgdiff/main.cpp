// tessera_imgdiff: compares two PNGs like the golden tests do, and writes a picture of the difference.
//   tessera_imgdiff EXPECTED.png ACTUAL.png [--tolerance 3] [--min-matching 0.999] [--diff diff.png]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "image_compare.hpp"

using namespace tessera;

int main(int argc, char** argv) {
    std::string expectedPath, actualPath, diffPath;
    int tolerance = 3;
    double minMatching = 0.999;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--tolerance") tolerance = std::atoi(next().c_str());
        else if (a == "--min-matching") minMatching = std::atof(next().c_str());
        else if (a == "--diff") diffPath = next();
        else if (expectedPath.empty()) expectedPath = a;
        else if (actualPath.empty()) actualPath = a;
        else {
            std::fprintf(stderr, "usage: tessera_imgdiff EXPECTED.png ACTUAL.png [--tolerance N] [--min-matching F] [--diff FILE]\n");
            return 2;
        }
    }
    if (actualPath.empty()) {
        std::fprintf(stderr, "usage: tessera_imgdiff EXPECTED.png ACTUAL.png [--tolerance N] [--min-matching F] [--diff FILE]\n");
        return 2;
    }
    auto expected = asset::loadImage(expectedPath, 4);
    auto actual = asset::loadImage(actualPath, 4);
    if (!expected || !actual) {
        std::fprintf(stderr, "%s%s", expected.diagnostics().str().c_str(), actual.diagnostics().str().c_str());
        return 2;
    }
    const tools::CompareResult r = tools::compareImages(*expected, *actual, tolerance);
    std::printf("%s\n", r.str().c_str());
    if (!diffPath.empty() && r.sameSize && !asset::writePng(diffPath, r.diff)) std::fprintf(stderr, "cannot write %s\n", diffPath.c_str());
    return r.passes(minMatching) ? 0 : 1;
}
