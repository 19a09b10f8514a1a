// AtomicFile: content appears only on commit; every failure leaves no file behind.
#include "../support/scratch_dir.hpp"
#include "turgor/io/atomic_file.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"

namespace fs = std::filesystem;
using turgor::io::AtomicFile;
using turgor::io::write_atomically;

using turgor::test::ScratchDir;

namespace {


std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

}  // namespace

TEST_CASE("commit makes the content appear under the target name") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "state.csv";
  {
    AtomicFile f(target);
    f.stream() << "a,b\n1,2\n";
    CHECK_FALSE(fs::exists(target));
    CHECK(fs::exists(f.temporary()));
    CHECK(f.temporary().parent_path() == dir.path);
    CHECK(dir.listing().size() == 1);
    CHECK_FALSE(f.committed());
    f.commit();
    CHECK(f.committed());
    CHECK_FALSE(fs::exists(f.temporary()));
  }
  CHECK(slurp(target) == "a,b\n1,2\n");
  CHECK(dir.listing() == std::vector<std::string>{"state.csv"});
}

TEST_CASE("commit replaces an existing file") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "out.txt";
  spit(target, "old content that is longer than the new one");
  write_atomically(target, [](std::ostream& os) { os << "new"; });
  CHECK(slurp(target) == "new");
  CHECK(dir.listing() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("destroying an uncommitted file leaves nothing behind") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "never.vtp";
  {
    AtomicFile f(target);
    f.stream() << "partial";
    f.stream().flush();
  }
  CHECK_FALSE(fs::exists(target));
  CHECK(dir.listing().empty());

  // An existing target survives an abandoned rewrite untouched.
  spit(target, "previous");
  {
    AtomicFile f(target);
    f.stream() << "replacement";
  }
  CHECK(slurp(target) == "previous");
  CHECK(dir.listing() == std::vector<std::string>{"never.vtp"});
}

TEST_CASE("a missing directory gives IoError naming the path and creates nothing") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "no_such_dir" / "out.csv";
  bool thrown = false;
  try {
    AtomicFile f(target);
  } catch (const turgor::IoError& e) {
    thrown = true;
    CHECK(std::string(e.what()).find(target.string()) != std::string::npos);
  }
  CHECK(thrown);
  CHECK_THROWS_AS(write_atomically(target, [](std::ostream& os) { os << "x"; }), turgor::IoError);
  CHECK_FALSE(fs::exists(target.parent_path()));
  CHECK(dir.listing().empty());
}

TEST_CASE("an exception in the writer keeps the previous content") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "series.csv";
  write_atomically(target, [](std::ostream& os) { os << "t,x\n0,1\n"; });
  CHECK_THROWS_AS(write_atomically(target,
                                   [](std::ostream& os) {
                                     os << "t,x\n0,1\n1,";
                                     throw std::runtime_error("simulation blew up");
                                   }),
                  std::runtime_error);
  CHECK(slurp(target) == "t,x\n0,1\n");
  CHECK(dir.listing() == std::vector<std::string>{"series.csv"});

  // Also when there was no previous file.
  const fs::path fresh = dir.path / "fresh.csv";
  CHECK_THROWS_AS(write_atomically(fresh,
                                   [](std::ostream&) { throw turgor::Error("no data"); }),
                  turgor::Error);
  CHECK_FALSE(fs::exists(fresh));
  CHECK(dir.listing() == std::vector<std::string>{"series.csv"});
}

TEST_CASE("a failed stream, a double commit and an unrenamable target throw IoError") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "bad.txt";
  {
    AtomicFile f(target);
    f.stream() << "something";
    f.stream().setstate(std::ios::badbit);  // as a full disk would
    CHECK_THROWS_AS(f.commit(), turgor::IoError);
    CHECK_FALSE(f.committed());
    CHECK_THROWS_AS(f.commit(), turgor::IoError);
  }
  CHECK(dir.listing().empty());

  {
    AtomicFile f(target);
    f.stream() << "ok";
    f.commit();
    CHECK_THROWS_AS(f.commit(), turgor::IoError);
  }
  CHECK(slurp(target) == "ok");

  // The target is a non-empty directory: the rename fails and the temporary is removed.
  const fs::path as_dir = dir.path / "taken";
  fs::create_directories(as_dir / "inner");
  {
    AtomicFile f(as_dir);
    f.stream() << "data";
    bool thrown = false;
    try {
      f.commit();
    } catch (const turgor::IoError& e) {
      thrown = true;
      CHECK(std::string(e.what()).find(as_dir.string()) != std::string::npos);
    }
    CHECK(thrown);
  }
  CHECK(dir.listing() == std::vector<std::string>{"bad.txt", "taken"});

  // A path without a file name.
  CHECK_THROWS_AS(AtomicFile(dir.path / ""), turgor::IoError);
}

TEST_CASE("simultaneous writers of one target use distinct temporaries") {
  ScratchDir dir("atomic");
  const fs::path target = dir.path / "shared.txt";
  AtomicFile a(target);
  AtomicFile b(target);
  CHECK(a.temporary() != b.temporary());
  a.stream() << "from a";
  b.stream() << "from b";
  a.commit();
  CHECK(slurp(target) == "from a");
  b.commit();
  CHECK(slurp(target) == "from b");
  CHECK(dir.listing() == std::vector<std::string>{"shared.txt"});
}
