// Image files and atomic writes: round trips, exact PNG codes, and that no failure leaves a
// file (target or temporary) behind.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "core/atomic_write.hpp"
#include "core/error.hpp"
#include "image/image_io.hpp"

namespace fs = std::filesystem;

namespace {

/// A fresh, empty folder per test, removed afterwards.
class ImageFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               fmt::format("volshadow-{}-{}-{}", info->name(), ::getpid(), counter++);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }

    /// Every name in the folder, to prove that nothing (not even a temporary) was left.
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_)) {
            names.push_back(entry.path().filename().string());
        }
        return names;
    }

    static std::string readText(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    fs::path dir_;
};

/// The message of the vs::Error that `f` throws; fails the test if it throws nothing else.
template <typename F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const vs::Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected vs::Error";
    return {};
}

vs::FloatImage oddValues(uint32_t width, uint32_t height, std::vector<std::string> channels) {
    vs::FloatImage image = vs::FloatImage::make(width, height, std::move(channels));
    // Values that half floats cannot hold, signs, a subnormal and -0: any lossy step shows.
    const float values[] = {0.1f,   -3.5e-7f, 1e30f, -0.0f,       1e-40f,  65505.0f,
                            -1e-3f, 3.14159f, 1.0f,  0.33333334f, -42.75f, 7e-20f};
    for (size_t i = 0; i < image.data.size(); ++i) {
        image.data[i] = values[i % std::size(values)] * (1.0f + static_cast<float>(i) * 1e-3f);
    }
    return image;
}

void expectBitExact(const vs::FloatImage& expected, const vs::FloatImage& actual) {
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    ASSERT_EQ(actual.channels, expected.channels);
    ASSERT_EQ(actual.data.size(), expected.data.size());
    for (size_t i = 0; i < expected.data.size(); ++i) {
        EXPECT_EQ(std::memcmp(&actual.data[i], &expected.data[i], sizeof(float)), 0)
            << "sample " << i << ": wrote " << expected.data[i] << ", read " << actual.data[i];
    }
}

/// The 8-bit codes of a PNG, read back through readImage (which gives code / 255).
std::vector<int> pngCodes(const vs::FloatImage& png) {
    std::vector<int> codes;
    for (float v : png.data) {
        codes.push_back(static_cast<int>(std::lround(v * 255.0f)));
    }
    return codes;
}

// --- atomic writes ---------------------------------------------------------------------------

using ImageAtomicWrite = ImageFileTest;

TEST_F(ImageAtomicWrite, TemporaryIsNextToTargetAndKeepsExtension) {
    const fs::path target = dir_ / "out.exr";
    fs::path seen;
    vs::writeFileAtomically(target, [&](const fs::path& temporary) {
        seen = temporary;
        EXPECT_TRUE(fs::exists(temporary));
        std::ofstream(temporary) << "payload";
    });
    EXPECT_EQ(seen.parent_path(), dir_);
    EXPECT_EQ(seen.extension(), ".exr");
    EXPECT_EQ(seen.filename().string().rfind(".out.exr.tmp-", 0), 0u) << seen;
    EXPECT_EQ(readText(target), "payload");
    EXPECT_EQ(entries(), std::vector<std::string>{"out.exr"});
}

TEST_F(ImageAtomicWrite, WriterThatThrowsLeavesNeitherTargetNorTemporary) {
    const fs::path target = dir_ / "out.png";
    EXPECT_THROW(vs::writeFileAtomically(target,
                                         [&](const fs::path& temporary) {
                                             std::ofstream(temporary) << "half of it";
                                             throw std::runtime_error("midway");
                                         }),
                 std::runtime_error);  // rethrown as it was, not wrapped
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageAtomicWrite, FailedWriteKeepsOldContentSuccessfulOneReplacesIt) {
    const fs::path target = dir_ / "notes.txt";
    vs::writeTextFileAtomically(target, "old");
    EXPECT_THROW(vs::writeFileAtomically(target,
                                         [&](const fs::path& temporary) {
                                             std::ofstream(temporary) << "new but broken";
                                             vs::fail("broken writer");
                                         }),
                 vs::Error);
    EXPECT_EQ(readText(target), "old");
    vs::writeTextFileAtomically(target, "new");
    EXPECT_EQ(readText(target), "new");
    EXPECT_EQ(entries(), std::vector<std::string>{"notes.txt"});
}

TEST_F(ImageAtomicWrite, MissingDirectoryNamesPathAndReason) {
    const fs::path target = dir_ / "missing" / "x.exr";
    bool called = false;
    const std::string message =
        errorOf([&] { vs::writeFileAtomically(target, [&](const fs::path&) { called = true; }); });
    EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    EXPECT_FALSE(called);
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageAtomicWrite, UnwritableDirectoryNamesPath) {
    const std::string message =
        errorOf([] { vs::writeTextFileAtomically("/proc/nope/x.txt", "x"); });
    EXPECT_NE(message.find("/proc/nope/x.txt"), std::string::npos) << message;
}

TEST_F(ImageAtomicWrite, ConcurrentWritersNeverMixContent) {
    const fs::path target = dir_ / "shared.txt";
    const std::string a(100000, 'a');
    const std::string b(100000, 'b');
    std::atomic<bool> torn{false};
    std::thread reader([&] {
        for (int i = 0; i < 200; ++i) {
            const std::string seen = readText(target);
            if (!seen.empty() && seen != a && seen != b) {
                torn = true;
            }
        }
    });
    std::thread writerA([&] {
        for (int i = 0; i < 20; ++i) {
            vs::writeTextFileAtomically(target, a);
        }
    });
    std::thread writerB([&] {
        for (int i = 0; i < 20; ++i) {
            vs::writeTextFileAtomically(target, b);
        }
    });
    writerA.join();
    writerB.join();
    reader.join();
    EXPECT_FALSE(torn);
    const std::string last = readText(target);
    EXPECT_TRUE(last == a || last == b);
    EXPECT_EQ(entries(), std::vector<std::string>{"shared.txt"});
}

// --- image files -----------------------------------------------------------------------------

using ImageIo = ImageFileTest;

TEST_F(ImageIo, FormatFromExtension) {
    EXPECT_EQ(vs::imageFormatFor("a/b.exr"), vs::ImageFormat::Exr);
    EXPECT_EQ(vs::imageFormatFor("B.EXR"), vs::ImageFormat::Exr);
    EXPECT_EQ(vs::imageFormatFor("c.png"), vs::ImageFormat::Png);
    const std::string message = errorOf([] { vs::imageFormatFor("dir/picture.xyz"); });
    EXPECT_NE(message.find("dir/picture.xyz"), std::string::npos) << message;
    EXPECT_NE(message.find("unknown image extension '.xyz' (use .exr or .png)"), std::string::npos)
        << message;
    EXPECT_THROW(vs::imageFormatFor("no_extension"), vs::Error);
}

TEST_F(ImageIo, ExrRoundTripIsBitExact) {
    const vs::FloatImage image = oddValues(3, 7, {"R", "G", "B"});
    const fs::path path = dir_ / "odd.exr";
    vs::writeImage(path, image);
    expectBitExact(image, vs::readImage(path));
    EXPECT_EQ(entries(), std::vector<std::string>{"odd.exr"});
}

TEST_F(ImageIo, ExrKeepsCustomChannelNamesAndOrder) {
    // OpenEXR sorts channels by name and OpenImageIO reads R, G, B, A first: the order must
    // still come back as written.
    const vs::FloatImage image = oddValues(7, 3, {"visibility", "B", "A", "R", "depth", "G"});
    const fs::path path = dir_ / "aov.exr";
    vs::writeImage(path, image);
    expectBitExact(image, vs::readImage(path));

    const vs::FloatImage single = oddValues(5, 2, {"transmittance"});
    vs::writeImage(dir_ / "single.exr", single);
    expectBitExact(single, vs::readImage(dir_ / "single.exr"));
}

TEST_F(ImageIo, PngHasExpectedCodes) {
    // 0 -> 0; 0.18 -> Reinhard 0.152542 -> sRGB 0.42690 -> 108.86 -> 109; 1 -> 0.5 -> 187.52 ->
    // 188; huge -> 255; negative -> 0.
    vs::FloatImage grey = vs::FloatImage::make(5, 1, {"Y"});
    grey.data = {0.0f, 0.18f, 1.0f, 1e30f, -2.0f};
    vs::writeImage(dir_ / "grey.png", grey);
    const vs::FloatImage png = vs::readImage(dir_ / "grey.png");
    EXPECT_EQ(png.width, 5u);
    EXPECT_EQ(png.height, 1u);
    EXPECT_EQ(png.channelCount(), 1u);
    EXPECT_EQ(pngCodes(png), (std::vector<int>{0, 109, 188, 255, 0}));
}

TEST_F(ImageIo, PngRgbTakesChannelsByNameAndAppliesExposure) {
    vs::FloatImage image = vs::FloatImage::make(1, 2, {"A", "B", "G", "R"});
    image.at(0, 0, 3) = 0.0f;   // R
    image.at(0, 0, 2) = 0.09f;  // G, with exposure 2 this is 0.18
    image.at(0, 0, 1) = 1e30f;  // B
    image.at(0, 0, 0) = 0.5f;   // alpha: left out
    image.at(0, 1, 3) = 0.09f;
    image.at(0, 1, 2) = 0.5f;  // -> 1.0
    image.at(0, 1, 1) = 0.0f;
    vs::writeImage(dir_ / "rgb.png", image, vs::PngOptions{vs::ToneMap{2.0f}});
    const vs::FloatImage png = vs::readImage(dir_ / "rgb.png");
    EXPECT_EQ(png.channels, (std::vector<std::string>{"R", "G", "B"}));
    EXPECT_EQ(pngCodes(png), (std::vector<int>{0, 109, 255, 109, 188, 0}));
}

TEST_F(ImageIo, FlatImageGivesFlatPng) {
    // OpenImageIO may dither when converting float to 8 bits; a flat input must stay flat.
    const vs::FloatImage flat = vs::FloatImage::make(64, 48, {"R", "G", "B"}, 0.3f);
    vs::writeImage(dir_ / "flat.png", flat);
    const std::vector<int> codes = pngCodes(vs::readImage(dir_ / "flat.png"));
    ASSERT_EQ(codes.size(), 64u * 48u * 3u);
    const int expected = vs::toneMapToSrgb8(0.3f);
    for (size_t i = 0; i < codes.size(); ++i) {
        ASSERT_EQ(codes[i], expected) << "sample " << i;
    }
}

TEST_F(ImageIo, PngRefusesChannelsItCannotShow) {
    const vs::FloatImage twoChannels = vs::FloatImage::make(2, 2, {"X", "Y"});
    const fs::path path = dir_ / "xy.png";
    const std::string message = errorOf([&] { vs::writeImage(path, twoChannels); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("X, Y"), std::string::npos) << message;
    EXPECT_THROW(vs::writeImage(dir_ / "bad.png", vs::FloatImage::make(1, 1, {"Y"}),
                                vs::PngOptions{vs::ToneMap{-1.0f}}),
                 vs::Error);
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageIo, UnknownExtensionWritesNothing) {
    const fs::path path = dir_ / "image.xyz";
    const std::string message =
        errorOf([&] { vs::writeImage(path, vs::FloatImage::make(2, 2, {"Y"})); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("'.xyz'"), std::string::npos) << message;
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageIo, UnwritablePathsNameThePath) {
    const vs::FloatImage image = vs::FloatImage::make(2, 2, {"R", "G", "B"}, 0.5f);
    for (const fs::path& path :
         {fs::path("/proc/nope/x.exr"), dir_ / "missing" / "x.exr", dir_ / "missing" / "x.png"}) {
        const std::string message = errorOf([&] { vs::writeImage(path, image); });
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    }
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageIo, NonFiniteImagesAreRefused) {
    vs::FloatImage image = vs::FloatImage::make(4, 3, {"R", "G", "B"}, 0.25f);
    image.at(1, 0, 0) = std::numeric_limits<float>::quiet_NaN();
    image.at(2, 2, 2) = std::numeric_limits<float>::infinity();
    image.at(3, 1, 1) = -std::numeric_limits<float>::infinity();
    for (const char* name : {"nan.exr", "nan.png"}) {
        const fs::path path = dir_ / name;
        const std::string message = errorOf([&] { vs::writeImage(path, image); });
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find("3 NaN or infinite"), std::string::npos) << message;
    }
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageIo, FailedImageWriteKeepsTheOldFile) {
    const fs::path path = dir_ / "keep.exr";
    const vs::FloatImage good = oddValues(3, 7, {"R", "G", "B"});
    vs::writeImage(path, good);
    vs::FloatImage bad = good;
    bad.data[5] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(vs::writeImage(path, bad), vs::Error);
    expectBitExact(good, vs::readImage(path));

    // Replacing works and leaves only the target.
    const vs::FloatImage other = oddValues(2, 2, {"Y"});
    vs::writeImage(path, other);
    expectBitExact(other, vs::readImage(path));
    EXPECT_EQ(entries(), std::vector<std::string>{"keep.exr"});
}

TEST_F(ImageIo, InconsistentOrEmptyImagesAreRefused) {
    vs::FloatImage shortData = vs::FloatImage::make(2, 2, {"R", "G", "B"});
    shortData.data.pop_back();
    EXPECT_THROW(vs::writeImage(dir_ / "short.exr", shortData), vs::Error);
    EXPECT_THROW(vs::writeImage(dir_ / "empty.exr", vs::FloatImage{}), vs::Error);
    EXPECT_THROW(vs::writeImage(dir_ / "dup.exr", vs::FloatImage::make(1, 1, {"R", "R"})),
                 vs::Error);
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageIo, ReadFailuresNameTheFile) {
    const fs::path missing = dir_ / "missing.exr";
    std::string message = errorOf([&] { vs::readImage(missing); });
    EXPECT_NE(message.find(missing.string()), std::string::npos) << message;

    const fs::path garbage = dir_ / "garbage.exr";
    std::ofstream(garbage) << "this is not an image";
    message = errorOf([&] { vs::readImage(garbage); });
    EXPECT_NE(message.find(garbage.string()), std::string::npos) << message;
}

}  // namespace
