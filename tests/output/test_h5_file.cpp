// H5File and AppendableDataset: exact round trips, overwrite protection, and the errors users see.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <chrono>
#include <thread>

#include "cosim/output/h5_file.hpp"
#include "test_support.hpp"

namespace cosim::output {
namespace {

using ::testing::HasSubstr;
using testing::error_of;
using testing::scratch_folder;

TEST(H5File, AttributesAndFixedDatasetsRoundTripExactly) {
  const auto path = scratch_folder() / "fixed.h5";
  const std::vector<double> matrix{0.1, -2.5e-300, 3.0, 1.0 / 3.0, 6.02214076e23, -0.0};
  const std::vector<std::int64_t> integers{0, -1, std::numeric_limits<std::int64_t>::max(),
                                           std::numeric_limits<std::int64_t>::min()};
  const std::string text = "time: {end: 1.0}\nmaterial: {friction: 0.3}  # ünïcödé\n";
  {
    H5File file = H5File::create(path, OverwritePolicy::kRefuse);
    file.write_dataset("/a/b/matrix", matrix, {2, 3});  // parents created on demand
    file.write_dataset("/ints", integers, {4});
    file.write_dataset("/scalar", std::vector<double>{42.5}, {});
    file.write_string_dataset("/text", text);
    file.create_group("/fluid/force");
    file.set_attribute("/", "name", "dem");
    file.set_attribute("/a/b/matrix", "units", "m");
    file.set_attribute("/fluid", "dt", 1.0e-5);
    file.set_attribute("/fluid", "count", std::int64_t{-7});
    file.set_attribute("/fluid", "count", std::int64_t{8});  // replaced in place
    file.set_attribute("/fluid", "dt", "now a string");      // replaced with another type
  }
  const H5File file = H5File::open_read(path);
  EXPECT_FALSE(file.writable());
  EXPECT_EQ(file.dataset_shape("/a/b/matrix"), (Shape{2, 3}));
  EXPECT_EQ(file.read_doubles("/a/b/matrix"), matrix);
  EXPECT_EQ(file.read_double_rows("/a/b/matrix", 1, 1), (std::vector<double>{1.0 / 3.0, 6.02214076e23, -0.0}));
  EXPECT_EQ(file.read_int64s("/ints"), integers);
  EXPECT_EQ(file.dataset_type("/ints"), ElementType::kInt64);
  EXPECT_EQ(file.dataset_shape("/scalar"), Shape{});
  EXPECT_EQ(file.read_doubles("/scalar"), std::vector<double>{42.5});
  EXPECT_EQ(file.read_string_dataset("/text"), text);
  EXPECT_EQ(file.string_attribute("/", "name"), "dem");
  EXPECT_EQ(file.string_attribute("/a/b/matrix", "units"), "m");
  EXPECT_EQ(file.int64_attribute("/fluid", "count"), 8);
  EXPECT_EQ(file.string_attribute("/fluid", "dt"), "now a string");
  EXPECT_TRUE(file.exists("/fluid/force"));
  EXPECT_FALSE(file.is_dataset("/fluid/force"));
  EXPECT_TRUE(file.is_dataset("/a/b/matrix"));
  EXPECT_FALSE(file.exists("/nothing/here"));
  EXPECT_EQ(file.children("/"), (std::vector<std::string>{"a", "fluid", "ints", "scalar", "text"}));
}

TEST(AppendableDataset, RowsAppendOneOrManyAtATimeAndReadBackExactly) {
  const auto path = scratch_folder() / "append.h5";
  {
    H5File file = H5File::create(path, OverwritePolicy::kRefuse);
    AppendableDataset position = file.create_appendable("/frames/position", ElementType::kFloat64, {3, 2});
    AppendableDataset step = file.create_appendable("/frames/step", ElementType::kInt64, {});
    for (int frame = 0; frame < 5; ++frame) {
      std::vector<double> row(6);
      for (int i = 0; i < 6; ++i) row[static_cast<std::size_t>(i)] = frame + 0.125 * i;
      position.append(row);
      const std::int64_t s = 100 * frame;
      step.append(std::span<const std::int64_t>(&s, 1));
    }
    step.append(std::vector<std::int64_t>{7, 8, 9});  // three rows at once
    EXPECT_EQ(position.rows(), 5U);
    EXPECT_EQ(step.rows(), 8U);
    file.flush();
  }
  const H5File file = H5File::open_read(path);
  EXPECT_EQ(file.dataset_shape("/frames/position"), (Shape{5, 3, 2}));
  EXPECT_EQ(file.read_double_rows("/frames/position", 3, 1),
            (std::vector<double>{3.0, 3.125, 3.25, 3.375, 3.5, 3.625}));
  EXPECT_EQ(file.read_int64s("/frames/step"), (std::vector<std::int64_t>{0, 100, 200, 300, 400, 7, 8, 9}));
}

TEST(AppendableDataset, ChunksHoldManySmallRowsAndAtLeastOneLargeRow) {
  H5File file = H5File::create(scratch_folder() / "chunks.h5", OverwritePolicy::kRefuse);
  // 64 KiB chunks by default: 8192 scalar rows of 8 bytes, 4 rows of 1000 points (16 kB), 1 row of 1 MB.
  EXPECT_EQ(file.create_appendable("/s", ElementType::kFloat64, {}).rows_per_chunk(), 8192U);
  EXPECT_EQ(file.create_appendable("/p", ElementType::kFloat64, {1000, 2}).rows_per_chunk(), 4U);
  EXPECT_EQ(file.create_appendable("/big", ElementType::kFloat64, {65536, 2}).rows_per_chunk(), 1U);
  AppendOptions compressed;
  compressed.deflate_level = 4;
  AppendableDataset z = file.create_appendable("/z", ElementType::kFloat64, {2}, compressed);
  z.append(std::vector<double>{1.5, 2.5});
  EXPECT_EQ(z.rows(), 1U);
}

TEST(AppendableDataset, WrongTypeOrPartialRowsAreErrorsNamingTheDataset) {
  const auto path = scratch_folder() / "wrong.h5";
  H5File file = H5File::create(path, OverwritePolicy::kRefuse);
  AppendableDataset com = file.create_appendable("/series/com", ElementType::kFloat64, {2});
  EXPECT_THAT(error_of([&] { com.append(std::vector<double>{1.0, 2.0, 3.0}); }),
              HasSubstr("/series/com: appending 3 values, not a non-zero multiple of the row size 2"));
  EXPECT_THAT(error_of([&] { com.append(std::vector<std::int64_t>{1, 2}); }),
              HasSubstr("appending int64 values to a float64 dataset"));
  EXPECT_THAT(error_of([&] { file.create_appendable("/zero", ElementType::kFloat64, {0, 2}); }),
              HasSubstr("zero extent"));
  EXPECT_EQ(com.rows(), 0U);
}

TEST(H5File, RefusesToOverwriteAndLeavesTheFileUntouched) {
  const auto path = scratch_folder() / "existing.h5";
  testing::write_bytes(path, "precious results\n");
  const auto mtime = std::filesystem::last_write_time(path);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string message = error_of([&] { H5File::create(path, OverwritePolicy::kRefuse); });
  EXPECT_EQ(message, path.string() + ": exists; refusing to overwrite it (use --force to replace it)");
  EXPECT_EQ(testing::file_bytes(path), "precious results\n");
  EXPECT_EQ(std::filesystem::last_write_time(path), mtime);

  {
    H5File replaced = H5File::create(path, OverwritePolicy::kOverwrite);
    replaced.set_attribute("/", "program", "dem");
  }
  EXPECT_EQ(H5File::open_read(path).string_attribute("/", "program"), "dem");
}

TEST(H5File, MissingFolderIsAClearError) {
  const auto path = scratch_folder() / "no" / "such" / "run.h5";
  EXPECT_EQ(error_of([&] { H5File::create(path, OverwritePolicy::kRefuse); }),
            path.string() + ": cannot create file: folder " + path.parent_path().string() + " does not exist");
}

TEST(H5File, ForeignTruncatedAndMissingFilesAreClearErrors) {
  const auto folder = scratch_folder();
  EXPECT_EQ(error_of([&] { H5File::open_read(folder / "absent.h5"); }), (folder / "absent.h5").string() + ": no such file");

  testing::write_bytes(folder / "foreign.h5", "particles:\n  list: []\n");
  EXPECT_EQ(error_of([&] { H5File::open_read(folder / "foreign.h5"); }),
            (folder / "foreign.h5").string() + ": not an HDF5 file");

  const auto whole = folder / "whole.h5";
  {
    H5File file = H5File::create(whole, OverwritePolicy::kRefuse);
    file.write_dataset("/frames/position", std::vector<double>(20000, 1.0), {10000, 2});
  }
  const std::string bytes = testing::file_bytes(whole);
  testing::write_bytes(folder / "truncated.h5", bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(error_of([&] { H5File::open_read(folder / "truncated.h5"); }),
              HasSubstr((folder / "truncated.h5").string() + ": cannot open HDF5 file (truncated or damaged): "));

  const H5File file = H5File::open_read(whole);
  EXPECT_EQ(error_of([&] { file.read_doubles("/frames/velocity"); }),
            whole.string() + ": missing dataset /frames/velocity");
  EXPECT_EQ(error_of([&] { file.read_doubles("/nowhere/velocity"); }),
            whole.string() + ": missing dataset /nowhere/velocity");
  EXPECT_EQ(error_of([&] { file.string_attribute("/", "program"); }),
            whole.string() + ": missing attribute program on /");
  EXPECT_THAT(error_of([&] { file.read_double_rows("/frames/position", 9999, 2); }),
              HasSubstr("rows [9999, 10001) outside its 10000 rows"));
}

}  // namespace
}  // namespace cosim::output
