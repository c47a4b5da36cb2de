// SPDX-License-Identifier: Apache-2.0
// A build without libpq refuses a PostgreSQL store by name, exit 2, and shows no part of the URI
// beyond its scheme (it may carry a password).
#include <gtest/gtest.h>

#include "../support/cli_run.hpp"

namespace asmplan {
namespace {

TEST(PostgresqlStore, ABuildWithoutLibpqSaysSo) {
    const auto r = testing::run({"db", "list", "postgresql://planner:secret@db.example/asmplan"});
    EXPECT_EQ(r.code, exit_bad_input);
    EXPECT_NE(r.err.find("built without PostgreSQL (libpq)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("secret"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace asmplan
