// tasp_consumer PROJECT: loads a TASP project through the installed core,
// plans it with the TASP planner and prints the refined plan.
// Exit 0 when a plan was found, 1 otherwise, 2 for a bad command line.
#include <tasp/project/project.hpp>
#include <tasp/scene/mesh.hpp>
#include <tasp/tamp/tamp.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tasp_consumer PROJECT.yaml\n";
    return 2;
  }
  tasp::scene::MeshCache meshes;
  const tasp::project::LoadedProject project = tasp::project::loadProject(argv[1], meshes);
  if (!project.ok()) {
    std::cerr << project.diagnostics.formatAll();
    return 1;
  }
  const tasp::tamp::PlanResult result = tasp::tamp::plan(project, tasp::tamp::PlanOptions{});
  if (result.status != tasp::tamp::PlanStatus::Solved || !result.plan) {
    std::cerr << "tasp_consumer: no plan: " << result.reason << "\n";
    return 1;
  }
  std::cout << result.plan->symbolicPlan();
  std::cout << "tasp_consumer: solved, " << result.plan->actions.size() << " actions\n";
  return 0;
}
