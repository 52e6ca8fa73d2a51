// core/batch's Slurm side (slurm.hpp): slices that cover every run once,
// the job script's quoting, sbatch's --array value, Slurm's state names,
// and what squeue and sacct print; and results.jsonl read while another
// process appends to it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tasp/batch/run_record.hpp"
#include "tasp/batch/slurm.hpp"

namespace tasp::batch {
namespace {

namespace fs = std::filesystem;

TEST(Slices, CoverEveryRunOnceInOrderWithSizesWithinOne) {
  for (std::size_t runs : {0u, 1u, 2u, 7u, 100u, 1001u})
    for (std::size_t parts : {1u, 2u, 3u, 7u, 1000u}) {
      const auto s = slices(runs, parts);
      ASSERT_FALSE(s.empty());
      EXPECT_EQ(s.size(), std::max<std::size_t>(1, std::min(runs, parts)));
      std::size_t next = 0, smallest = runs, largest = 0;
      for (const Slice& x : s) {
        EXPECT_EQ(x.first, next) << "contiguous, in order";
        next += x.count;
        smallest = std::min(smallest, x.count);
        largest = std::max(largest, x.count);
      }
      EXPECT_EQ(next, runs) << runs << " runs in " << parts;
      EXPECT_LE(largest - smallest, 1u);
    }
}

TEST(Slices, SliceSpecIsIOfNWithIBelowN) {
  EXPECT_EQ(parseSliceSpec("0/4"), std::make_pair(std::size_t{0}, std::size_t{4}));
  EXPECT_EQ(parseSliceSpec("3/4"), std::make_pair(std::size_t{3}, std::size_t{4}));
  for (const char* bad : {"4/4", "1/0", "-1/4", "1", "a/b", "1/4/5", "", "/", " 1/4"})
    EXPECT_FALSE(parseSliceSpec(bad)) << bad;
}

TEST(SlurmScript, QuotesWordsAndRefusesLineBreaks) {
  EXPECT_EQ(*shellWord("/usr/bin/tasp"), "/usr/bin/tasp");
  EXPECT_EQ(*shellWord("/a b/c.yaml"), "'/a b/c.yaml'");
  EXPECT_EQ(*shellWord("it's $HOME"), "'it'\\''s $HOME'");
  EXPECT_EQ(*shellWord(""), "''");
  EXPECT_FALSE(shellWord("a\nb"));

  SlurmScript s;
  s.tasp = "/opt/tasp/bin/tasp";
  s.batchFile = "/home/me/my batch.yaml";
  s.slices = 7;
  s.jobsPerTask = 2;
  std::string error;
  const std::string script = slurmJobScript(s, error);
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(script.rfind("#!/bin/sh\n", 0), 0u);
  EXPECT_NE(script.find("exec /opt/tasp/bin/tasp batch run '/home/me/my batch.yaml' --resume "
                        "--slice \"$SLURM_ARRAY_TASK_ID/7\" -j 2\n"),
            std::string::npos)
      << script;
  EXPECT_EQ(script.find("--allow-programs"), std::string::npos);
  s.batchFile = "/x\n/rm -rf ~";
  EXPECT_TRUE(slurmJobScript(s, error).empty());
  EXPECT_NE(error.find("line break"), std::string::npos);
}

TEST(SlurmScript, ArraySpecJoinsRunsOfIndices) {
  EXPECT_EQ(arraySpec({0, 1, 2, 3}, 0), "0-3");
  EXPECT_EQ(arraySpec({5, 0, 1, 3, 1}, 0), "0-1,3,5");
  EXPECT_EQ(arraySpec({2}, 4), "2%4");
}

TEST(SlurmScript, TaskTimeCoversEveryWaveOfRuns) {
  // 10 runs, 2 at a time: 5 waves of (60 + 8) s = 340 s, plus a minute:
  // 400 s, rounded up to 7 minutes.
  EXPECT_EQ(taskMinutes(10, 2, 60), 7);
  EXPECT_EQ(taskMinutes(1, 1, 1), 2);
  EXPECT_GE(taskMinutes(3, 1, 600) * 60, 3 * 600);
}

TEST(SlurmStates, SlurmNamesMapToFiveStates) {
  EXPECT_EQ(taskStateFromSlurm("PENDING"), TaskState::Pending);
  EXPECT_EQ(taskStateFromSlurm("RUNNING"), TaskState::Running);
  EXPECT_EQ(taskStateFromSlurm("COMPLETING"), TaskState::Running);
  EXPECT_EQ(taskStateFromSlurm("COMPLETED"), TaskState::Completed);
  EXPECT_EQ(taskStateFromSlurm("CANCELLED by 0"), TaskState::Cancelled);
  EXPECT_EQ(taskStateFromSlurm("TIMEOUT"), TaskState::Failed);
  EXPECT_EQ(taskStateFromSlurm("OUT_OF_MEMORY"), TaskState::Failed);
  EXPECT_EQ(taskStateFromSlurm("NODE_FAIL"), TaskState::Failed);
  EXPECT_EQ(taskStateFromSlurm("SOMETHING_NEW"), TaskState::Unknown);
}

TEST(SlurmStates, SqueueAndSacctLinesGiveEachTasksState) {
  const auto q = parseSqueueStates("2|RUNNING\n0|COMPLETED\n[3-5%2]|PENDING\nnonsense\n");
  ASSERT_EQ(q.size(), 5u);
  EXPECT_EQ(q.at(0), "COMPLETED");
  EXPECT_EQ(q.at(2), "RUNNING");
  EXPECT_EQ(q.at(4), "PENDING");
  const auto a = parseSacctStates(
      "42_0|COMPLETED\n42_0.batch|COMPLETED\n42_1|CANCELLED by 0\n42_[2-3]|PENDING\n"
      "420_9|FAILED\n",
      "42");
  ASSERT_EQ(a.size(), 4u) << "job 420 is another job";
  EXPECT_EQ(a.at(1), "CANCELLED by 0");
  EXPECT_EQ(a.at(3), "PENDING");
}

TEST(SlurmJobsFile, RoundTripsAndSaysWhyABadOneIsBad) {
  SlurmJobs jobs;
  jobs.jobs.push_back({"17", 4, {0, 1, 2, 3}, "2026-01-01T00:00:00Z", {"--parsable", "job.sh"}});
  jobs.jobs.push_back({"23", 4, {2}, "2026-01-02T00:00:00Z", {}});
  const fs::path p = fs::temp_directory_path() / ("tasp-jobs-" + std::to_string(::getpid()));
  std::ofstream(p) << slurmJobsJson(jobs);
  const SlurmJobs back = readSlurmJobs(p.string());
  EXPECT_TRUE(back.error.empty()) << back.error;
  ASSERT_EQ(back.jobs.size(), 2u);
  EXPECT_EQ(back.jobs[1].id, "23");
  EXPECT_EQ(back.jobs[1].indices, std::vector<std::size_t>{2});
  EXPECT_EQ(back.jobs[0].sbatch, jobs.jobs[0].sbatch);
  std::ofstream(p) << "{\"jobs\": [{\"job_id\": 5}]}";
  const SlurmJobs bad = readSlurmJobs(p.string());
  EXPECT_TRUE(bad.jobs.empty());
  EXPECT_NE(bad.error.find("not a list of Slurm jobs"), std::string::npos) << bad.error;
  fs::remove(p);
  EXPECT_TRUE(readSlurmJobs(p.string()).error.empty()) << "no file: no jobs";
}

TEST(ResultsFile, ALastLineBeingAppendedIsNotRecordedYetButABadLineIsAnError) {
  RunRecord r;
  r.id = "001-x-s1-m1";
  r.status = RunStatus::Ok;
  const std::string line = recordJson(r);
  const fs::path p = fs::temp_directory_path() / ("tasp-results-" + std::to_string(::getpid()));
  // Another process's single write, seen half done.
  std::ofstream(p, std::ios::binary) << line << "\n" << line.substr(0, line.size() / 2);
  ResultsFile rf = readResults(p.string());
  EXPECT_TRUE(rf.errors.empty()) << rf.errors.front();
  EXPECT_EQ(rf.records.size(), 1u);
  // The same half line with a newline after it is a broken file.
  std::ofstream(p, std::ios::binary) << line << "\n" << line.substr(0, line.size() / 2) << "\n";
  rf = readResults(p.string());
  ASSERT_EQ(rf.errors.size(), 1u);
  EXPECT_NE(rf.errors[0].find(":2: not a run record"), std::string::npos) << rf.errors[0];
  fs::remove(p);
}

}  // namespace
}  // namespace tasp::batch
