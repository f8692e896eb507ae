// The one reader and the one writer of the CLI's files (file_input.hpp, file_output.hpp) and the one
// JSON text parser (json_text.hpp): size limits, non-regular files, symbolic link loops, devices
// and FIFOs as outputs, refusing to replace an input, and the messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "gazelight/platform/file_input.hpp"
#include "gazelight/platform/file_output.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/platform/json_text.hpp"

namespace gazelight::platform {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("gazelight-file-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& contents) const {
    std::ofstream(file(name), std::ios::binary) << contents;
    return file(name);
  }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  fs::path dir_;
};

TEST_F(FileIoTest, ReadsARegularFileWithinItsLimit) {
  const std::string path = write("a.txt", "hello");
  Result<std::string> text = read_file(path, "test file", 5);
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(*text, "hello");
  Result<std::string> too_big = read_file(path, "test file", 4);
  ASSERT_FALSE(too_big.ok());
  EXPECT_EQ(too_big.error().message, path + ": the test file is 5 bytes; the largest accepted is 4 bytes");
}

TEST_F(FileIoTest, RefusesDevicesDirectoriesLoopsAndMissingFilesByName) {
  fs::create_symlink("/dev/zero", file("zero.json"));
  fs::create_symlink(file("loop-b"), file("loop-a"));
  fs::create_symlink(file("loop-a"), file("loop-b"));
  const std::vector<std::pair<std::string, std::string>> cases{
      {"/dev/zero", "/dev/zero: cannot open scene file: it is a character device, not a regular file"},
      {file("zero.json"), file("zero.json") + ": cannot open scene file: it is a character device"},
      {dir_.string(), dir_.string() + ": cannot open scene file: it is a directory, not a regular file"},
      {file("loop-a"), file("loop-a") + ": cannot open scene file: a symbolic link loop"},
      {file("none"), file("none") + ": cannot open scene file: No such file or directory"},
  };
  for (const auto& [path, expected] : cases) {
    Result<std::string> text = read_file(path, "scene file", kMaxSceneFileBytes);
    ASSERT_FALSE(text.ok()) << path;
    EXPECT_THAT(text.error().message, HasSubstr(expected));
    Result<std::uintmax_t> size = check_input_file(path, "scene file", kMaxSceneFileBytes);
    ASSERT_FALSE(size.ok()) << path;
    EXPECT_THAT(size.error().message, HasSubstr(expected));
  }
}

TEST_F(FileIoTest, AFifoWithoutAWriterIsRefusedWithoutWaiting) {
  ASSERT_EQ(::mkfifo(file("fifo").c_str(), 0600), 0);
  Result<std::string> text = read_file(file("fifo"), "trace file", kMaxTraceFileBytes);
  ASSERT_FALSE(text.ok());
  EXPECT_THAT(text.error().message, HasSubstr("it is a FIFO, not a regular file"));
}

TEST_F(FileIoTest, StreamsAreReadUpToTheLimit) {
  std::FILE* zero = std::fopen("/dev/zero", "rb");
  ASSERT_NE(zero, nullptr);
  Result<std::string> text = read_stream(zero, "<stdin>", "input", 100000);
  std::fclose(zero);
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error().message, "<stdin>: the input is larger than 97.7 KB, the largest accepted");
  std::FILE* small = std::fopen(write("s", "{}").c_str(), "rb");
  Result<std::string> ok = read_stream(small, "<stdin>", "input", 100000);
  std::fclose(small);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(*ok, "{}");
}

TEST_F(FileIoTest, FormatsByteCounts) {
  EXPECT_EQ(format_bytes(64 * kMiB), "64 MB");
  EXPECT_EQ(format_bytes(std::uintmax_t{1} << 30), "1 GB");
  EXPECT_EQ(format_bytes((std::uintmax_t{41} << 30) / 10), "4.1 GB");
  EXPECT_EQ(format_bytes(1), "1 byte");
}

TEST_F(FileIoTest, ReplacesARegularFileAtomically) {
  const std::string path = write("out.txt", "old");
  ASSERT_TRUE(write_output_text(path, "new").ok());
  EXPECT_EQ(slurp(path), "new");
  ASSERT_TRUE(write_output_text(file("fresh.txt"), "x").ok());
  EXPECT_EQ(slurp(file("fresh.txt")), "x");
  // No temporary file is left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
}

TEST_F(FileIoTest, WritesThroughACharacterDeviceWithoutReplacingIt) {
  Result<OutputTarget> target = check_output_path("/dev/null");
  ASSERT_TRUE(target.ok()) << target.error().message;
  EXPECT_EQ(*target, OutputTarget::kStream);
  ASSERT_TRUE(write_output_text("/dev/null", "discarded").ok());
  const std::vector<uint8_t> rgba(4 * 4 * 4, 200);
  ASSERT_TRUE(write_png("/dev/null", 4, 4, rgba).ok());
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // /dev/full: the write error is reported, the device stays.
  Status full = write_output_text("/dev/full", "x");
  ASSERT_FALSE(full.ok());
  EXPECT_THAT(full.error().message, HasSubstr("/dev/full: cannot write: "));
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(FileIoTest, WritesThroughASymbolicLinkWithoutReplacingIt) {
  const std::string target = write("target.txt", "a much longer old text");
  fs::create_symlink(target, file("link.txt"));
  ASSERT_TRUE(write_output_text(file("link.txt"), "new").ok());
  EXPECT_TRUE(fs::is_symlink(file("link.txt")));
  EXPECT_EQ(slurp(target), "new");
}

TEST_F(FileIoTest, WritesThroughAFifoToItsReader) {
  const std::string fifo = file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  const Status written = write_output_text(fifo, "through the pipe");
  reader.join();
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(received, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(FileIoTest, OutputFileStreamsToAFifoAndCommitsAFileByRename) {
  const std::string fifo = file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  {
    Result<OutputFile> out = OutputFile::open(fifo);
    ASSERT_TRUE(out.ok()) << out.error().message;
    EXPECT_TRUE(out->is_stream());
    ASSERT_TRUE(out->write("a\n").ok());
    ASSERT_TRUE(out->write("b\n").ok());
    ASSERT_TRUE(out->commit().ok());
  }
  reader.join();
  EXPECT_EQ(received, "a\nb\n");

  const std::string path = file("trace.csv");
  Result<OutputFile> out = OutputFile::open(path);
  ASSERT_TRUE(out.ok());
  ASSERT_TRUE(out->write("x").ok());
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".partial"));
  ASSERT_TRUE(out->commit().ok());
  EXPECT_EQ(slurp(path), "x");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  // Dropped without commit(): the partial file goes too (unless kept for inspection).
  {
    Result<OutputFile> dropped = OutputFile::open(file("dropped.csv"));
    ASSERT_TRUE(dropped.ok());
  }
  EXPECT_FALSE(fs::exists(file("dropped.csv.partial")));
}

TEST_F(FileIoTest, RefusesToReplaceAnInputOrADirectory) {
  const std::string input = write("scene.json", "{}");
  ASSERT_TRUE(read_file(input, "scene file", kMaxSceneFileBytes).ok());
  fs::create_symlink(input, file("link.png"));
  for (const std::string& path : {input, file("link.png")}) {
    const Status written = write_output_text(path, "PNG");
    ASSERT_FALSE(written.ok());
    EXPECT_EQ(written.error().message, path + " is the scene file being read");
  }
  EXPECT_EQ(slurp(input), "{}");
  EXPECT_FALSE(OutputFile::open(input).ok());
  const Status directory = write_output_text(dir_.string(), "x");
  ASSERT_FALSE(directory.ok());
  EXPECT_THAT(directory.error().message, HasSubstr(dir_.string() + " is a directory"));
}

TEST_F(FileIoTest, OutputDirectoriesAreRemovedUnlessKept) {
  const fs::path made = dir_ / "a" / "b";
  {
    Result<OutputDirectory> out = OutputDirectory::create(made);
    ASSERT_TRUE(out.ok()) << out.error().message;
    EXPECT_TRUE(fs::is_directory(made));
    ASSERT_TRUE(write_output_text((made / "latency.txt").string(), "x").ok());
  }
  EXPECT_FALSE(fs::exists(dir_ / "a"));
  {
    Result<OutputDirectory> out = OutputDirectory::create(made);
    ASSERT_TRUE(out.ok());
    out->keep();
  }
  EXPECT_TRUE(fs::is_directory(made));
  // An existing directory is never removed.
  { ASSERT_TRUE(OutputDirectory::create(made).ok()); }
  EXPECT_TRUE(fs::is_directory(made));
}

TEST_F(FileIoTest, ChecksImageSizeFromTheHeaderBeforeDecoding) {
  // A PNG signature and an IHDR chunk claiming 100000x100000 (no image data follows).
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png += std::string("\0\0\0\x0dIHDR", 8);
  png += std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0\x08\x06\x00\x00\x00", 13);
  png += std::string(4, '\0');
  const std::string path = write("texture.png", png);
  Result<RgbaImage> image = load_image(path);
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.error().message, path + " is 100000x100000; the largest side accepted is 16384");
  Result<ImageInfo> info = read_image_info(path);
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.error().message, image.error().message);
  // Within the side limit but too many pixels: a TGA header claiming 13876x14391 (19 bytes).
  const std::string tga("\x00\x00\x02\x00\x00\x25\x26\x27\x28\x29\x2a\x35\x34\x36\x37\x38\x08\x0b\x03", 19);
  const std::string tga_path = write("huge.tga", tga);
  Result<RgbaImage> huge = load_image(tga_path);
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().message,
            tga_path + " is 13876x14391 (199 megapixels); the most accepted is 67 megapixels");
  Result<RgbaImage> zero = load_image("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error().message, HasSubstr("/dev/zero: cannot open image: it is a character device"));
}

TEST(JsonText, ParsesCommentsAndNamesTheFileAndPlaceOfErrors) {
  Result<nlohmann::json> ok = parse_json_text("// c\n{\"a\": [1, 2]}", "x.json");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ((*ok)["a"][1], 2);
  Result<nlohmann::json> bad = parse_json_text("{\n  \"a\": tru }", "x.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.error().message, HasSubstr("x.json:2:"));
  EXPECT_THAT(bad.error().message, HasSubstr(": malformed JSON: syntax error"));
}

TEST(JsonText, NumberOverflowIsAnErrorWithItsPlace) {
  Result<nlohmann::json> overflow = parse_json_text("{\"ipd_mm\":\n   1e999}", "p.json");
  ASSERT_FALSE(overflow.ok());
  EXPECT_EQ(overflow.error().message,
            "p.json:2:4: the number 1e999 is out of range (larger than a double holds)");
}

TEST(JsonText, RefusesAKeyGivenTwice) {
  Result<nlohmann::json> twice = parse_json_text(R"({"a": [{"b": 1, "b": 2}]})", "d.json");
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().message, "d.json: /a/0/b: key given twice in the same object");
  // The same key in two objects is fine.
  EXPECT_TRUE(parse_json_text(R"([{"b": 1}, {"b": 2}])", "d.json").ok());
}

TEST(JsonText, CutsEchoedInputToEightyCharacters) {
  const std::string key(1 << 20, 'k');
  Result<nlohmann::json> twice = parse_json_text("{\"" + key + "\": 1, \"" + key + "\": 2}", "d.json");
  ASSERT_FALSE(twice.ok());
  EXPECT_LE(twice.error().message.size(), 160u);
  Result<nlohmann::json> unterminated = parse_json_text("{\"" + key, "u.json");
  ASSERT_FALSE(unterminated.ok());
  EXPECT_LE(unterminated.error().message.size(), 240u);
  EXPECT_EQ(shorten_for_message(key).size(), 80u);
  EXPECT_EQ(shorten_for_message("short"), "short");
}

}  // namespace
}  // namespace gazelight::platform
