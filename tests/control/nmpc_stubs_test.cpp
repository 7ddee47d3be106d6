// The NMPC's replacements of library symbols (Ipopt's CPU timer, MUMPS 5.5's save-file sizing)
// and the Ipopt options they make meaningless (docs/design.md section 12).
#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <stdexcept>
#include <string>

#include "control/nmpc.h"
#include "control/nmpc_problem.h"
#include "tests/control/nmpc_loop.h"

#ifdef TELEOPSIM_MUMPS_5_5
#include <dmumps_c.h>
#endif

namespace teleopsim::control {
namespace {

using namespace testing_nmpc;

#ifdef TELEOPSIM_MUMPS_5_5
constexpr MUMPS_INT kMumpsUseCommWorld = -987654;  // MUMPS' sequential "communicator"
#endif

TEST(Nmpc, IpoptCpuTimeReadsZero) {
  // control/nmpc.cpp replaces Ipopt::CpuTime and Ipopt::SysTime (getrusage per timed task): the
  // CPU time of a solve, which libipopt sums from its own calls, is then exactly 0.
  NmpcParams params;
  params.max_iterations = 3;
  const Ipopt::SmartPtr<NmpcProblem> problem = new NmpcProblem(params);
  problem->SetData({{0.0, 0.0, 0.0}, kSpeed, 0.0}, {{kSpeed, 1.0, 0.0}, kSpeed});
  problem->Rollout({0.0, 0.0}, &problem->start());
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  ASSERT_TRUE(app->Options()->SetIntegerValue("print_level", 0));
  ASSERT_TRUE(app->Options()->SetStringValue("sb", "yes"));
  ASSERT_TRUE(app->Options()->SetIntegerValue("max_iter", params.max_iterations));
  ASSERT_EQ(app->Initialize(""), Ipopt::Solve_Succeeded);
  app->OptimizeTNLP(problem);
  ASSERT_EQ(app->Statistics()->IterationCount(), params.max_iterations);
  EXPECT_EQ(app->Statistics()->TotalCpuTime(), 0.0);
  EXPECT_GT(app->Statistics()->TotalWallclockTime(), 0.0);
}

TEST(Nmpc, OptionsThatNeedIpoptsCpuTimeAreRefused) {
  // With CpuTime replaced these would never act; the message names the way out.
  for (const char* name :
       {"max_cpu_time", "print_timing_statistics", "timing_statistics", "Max_CPU_Time"}) {
    EXPECT_THROW(CheckIpoptOption(name), std::invalid_argument) << name;
  }
  try {
    CheckIpoptOption("max_cpu_time");
    ADD_FAILURE() << "max_cpu_time accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("max_cpu_time"), std::string::npos) << message;
    EXPECT_NE(message.find("section 12"), std::string::npos) << message;
    EXPECT_NE(message.find("nmpc.realtime_deadline_ms"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(CheckIpoptOption("tol"));
  EXPECT_NO_THROW(CheckIpoptOption("max_iter"));
}

#ifdef TELEOPSIM_MUMPS_5_5
TEST(Nmpc, MumpsSaveSizeEstimateReadsZero) {
  // control/nmpc.cpp replaces MUMPS 5.5's save-file sizing: after an analysis through MUMPS' C
  // interface (a 2 x 2 symmetric system) the size it reports, RINFO(7) in MB, is exactly 0 (the
  // library's own routine gives 0.011 MB here).
  DMUMPS_STRUC_C id{};
  id.job = -1;  // initialise
  id.par = 1;
  id.sym = 2;
  id.comm_fortran = kMumpsUseCommWorld;
  dmumps_c(&id);
  id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;  // no output streams
  id.icntl[3] = 0;
  MUMPS_INT rows[] = {1, 2, 2};
  MUMPS_INT cols[] = {1, 1, 2};
  double values[] = {4.0, 1.0, 3.0};
  id.n = 2;
  id.nnz = 3;
  id.irn = rows;
  id.jcn = cols;
  id.a = values;
  id.job = 1;  // analysis
  dmumps_c(&id);
  EXPECT_EQ(id.infog[0], 0);
  EXPECT_EQ(id.rinfo[6], 0.0);
  id.job = -2;  // release
  dmumps_c(&id);
}
#endif

}  // namespace
}  // namespace teleopsim::control
