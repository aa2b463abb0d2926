#include "hopsim/study/shard_merge.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "hopsim/core/errors.hpp"
#include "hopsim/study/study_csv.hpp"
#include "study_test_support.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

const CsvRow kHeader{"case", "index", "controller.ks", "verdict", "wall_s"};

class ShardMerge : public test::StudyDirectory {
 protected:
  std::string shard(const std::string& name, const std::string& text) const {
    test::write_text(dir_ / name, text);
    return (dir_ / name).string();
  }
  std::string out() const { return (dir_ / "merged.csv").string(); }

  // The merge's InputError message; fails the test when there is none.
  std::string refusal(const std::vector<std::string>& shards, const Study* study = nullptr) const {
    try {
      merge_sweeps(out(), shards, study);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "merged";
    return "";
  }
};

TEST_F(ShardMerge, RowsComeOutInCaseOrderWhateverTheShardOrder) {
  const auto odd =
      shard("s1.csv", csv_text(kHeader, {{"b", "1", "2500", "fell", "0.5"}, {"d", "3", "3500", "stable", "0.1"}}));
  const auto even =
      shard("s0.csv", csv_text(kHeader, {{"a", "0", "2000", "stable", "0.2"}, {"c", "2", "3000", "stable", "0.3"}}));
  const SweepResult result = merge_sweeps(out(), {odd, even}, nullptr);
  EXPECT_EQ(result.cases, 4u);
  EXPECT_EQ(result.stable, 3u);
  EXPECT_EQ(result.written, std::vector<std::string>{out()});
  EXPECT_EQ(test::slurp(out()), csv_text(kHeader, {{"a", "0", "2000", "stable", "0.2"},
                                                   {"b", "1", "2500", "fell", "0.5"},
                                                   {"c", "2", "3000", "stable", "0.3"},
                                                   {"d", "3", "3500", "stable", "0.1"}}));
}

TEST_F(ShardMerge, ACaseInTwoShardsMustAgreeApartFromTiming) {
  const auto first = shard("s0.csv", csv_text(kHeader, {{"a", "0", "2000", "stable", "0.2"}}));
  const auto again = shard("s1.csv", csv_text(kHeader, {{"a", "0", "2000", "stable", "9.9"}}));
  EXPECT_EQ(merge_sweeps(out(), {first, again}, nullptr).cases, 1u);
  EXPECT_EQ(read_csv(out()).rows[0][4], "0.2");  // the first shard's
  const auto other = shard("s2.csv", csv_text(kHeader, {{"a", "0", "2000", "fell", "0.2"}}));
  fs::remove(out());
  const std::string message = refusal({first, other});
  for (const char* part : {"s2.csv", "case a", "verdict is fell", "s0.csv has stable"})
    EXPECT_NE(message.find(part), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(ShardMerge, TornRowsOfAKilledShardAreLeftOut) {
  const auto killed = shard("s0.csv", csv_text(kHeader, {{"a", "0", "2000", "stable", "0.2"}, {"b", "1"}}) + "c,2,30");
  EXPECT_EQ(merge_sweeps(out(), {killed}, nullptr).cases, 1u);
}

TEST_F(ShardMerge, WhatIsNotAShardOfTheSameStudyIsRefused) {
  const auto good = shard("s0.csv", csv_text(kHeader, {{"a", "0", "2000", "stable", "0.2"}}));
  EXPECT_NE(refusal({shard("x.csv", "name,value\nks,2000\n")}).find("not a hopsweep CSV"), std::string::npos);
  EXPECT_NE(refusal({good, shard("y.csv", "case,index,k1\n")}).find("columns differ"), std::string::npos);
  EXPECT_NE(refusal({shard("z.csv", "case,index\nq,first\n")}).find("not a number"), std::string::npos);
  EXPECT_NE(refusal({}).find("no shard files"), std::string::npos);
  EXPECT_FALSE(fs::exists(out()));
}

Study three_cases(double duration_s) {
  Study study = parse_study(
      "[study]\nprogram = \"monopod\"\n"
      "[[case]]\nid = \"a\"\ncontroller.ks = 2000.0\n"
      "[[case]]\nid = \"b\"\ncontroller.ks = 2500.0\n"
      "[[case]]\nid = \"c\"\ncontroller.ks = 3000.0\n",
      "three.toml");
  set_study_duration(study, duration_s);
  return study;
}

TEST_F(ShardMerge, WithTheStudyShardsMergeToTheUnshardedSweepAndItsReport) {
  const Study study = three_cases(1);
  std::vector<std::string> shards;
  for (int k = 0; k < 2; ++k) {
    SweepOptions o;
    o.out_path = (dir_ / ("s." + std::to_string(k) + "-of-2.csv")).string();
    o.shard_index = k;
    o.shard_count = 2;
    run_sweep(study, o, nullptr);
    shards.push_back(o.out_path);
  }
  SweepOptions whole;
  whole.out_path = (dir_ / "whole.csv").string();
  run_sweep(study, whole, nullptr);

  const SweepResult merged = merge_sweeps(out(), shards, &study);
  EXPECT_EQ(merged.written, (std::vector<std::string>{out(), (dir_ / "merged.md").string()}));
  EXPECT_TRUE(merged.warnings.empty());
  test::expect_same_results(out(), whole.out_path);
  EXPECT_TRUE(fs::exists(dir_ / "merged.md"));

  const SweepResult one_shard = merge_sweeps(out(), {shards[1]}, &study);
  EXPECT_EQ(one_shard.cases, 1u);
  EXPECT_EQ(one_shard.warnings,
            (std::vector<std::string>{"case a is in none of the shards", "case c is in none of the shards"}));

  const Study longer = three_cases(2);
  EXPECT_NE(refusal(shards, &longer).find("does not match"), std::string::npos);
}

}  // namespace
}  // namespace hopsim
