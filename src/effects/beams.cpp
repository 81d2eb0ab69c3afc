#include "hooke/effects/beams.hpp"

#include "hooke/core/error.hpp"
#include "hooke/io/block_files.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>

namespace hooke {

namespace {

/// d = X_prev - 2 X_curr + X_next - curvature of local beam g.
KOKKOS_INLINE_FUNCTION void bending(const ConstDofView& x, const StencilLayout& layout,
                                    const Kokkos::View<double* [3], DeviceType>& curvature,
                                    LocalOrdinal g, double d[3]) {
  const LocalOrdinal p = layout.nodes(g, 0), c = layout.nodes(g, 1), n = layout.nodes(g, 2);
  for (int a = 0; a < 3; ++a)
    d[a] = x(3 * p + a) - 2 * x(3 * c + a) + x(3 * n + a) - curvature(g, a);
}

/// One owned node: its share of every beam it belongs to, gathered (Springs' pattern): the
/// beam's terms are evaluated by the owner of each of its nodes, which writes its own rows only.
struct BeamAssembly {
  ConstDofView x;
  DofView r;
  ScalarView magnitude;
  ValuesView values;
  BlockLayout layout;
  StencilLayout beams;
  ScalarView rigidity;
  Kokkos::View<double* [3], DeviceType> curvature;
  double h2;

  KOKKOS_INLINE_FUNCTION void operator()(const LocalOrdinal k) const {
    constexpr double w[3] = {1, -2, 1};
    const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (LocalOrdinal m = beams.start(k); m < beams.start(k + 1); ++m) {
      const LocalOrdinal g = beams.group(m);
      double d[3];
      bending(x, beams, curvature, g, d);
      // -h^2 F_k = h^2 dE/dX_k = h^2 c w_k d.
      const double s = h2 * rigidity(g) * w[beams.role(m)];
      for (int a = 0; a < 3; ++a) r(3 * k + a) += s * d[a];
      if (magnitude.extent(0) > 0)
        magnitude(k) += Kokkos::Experimental::fabs(s) *
                        Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (values.extent(0) > 0)
        for (int b = 0; b < 3; ++b)
          layout.addBlock<Writers::Single>(values, k, beams.blocks(m, b), s * w[b], identity);
    }
  }
};

}  // namespace

EffectRegistration Beams::registration() {
  EffectRegistration registration{
      "Beams",
      "IBAMR's three-point bending: energy c/2 |X_prev - 2 X_curr + X_next - curvature|^2 for "
      "each beam of an IBAMR .beam file",
      [] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Beams"));
        valid->set("File", "",
                   "IBAMR .beam file (first line M, then 'prev curr next rigidity [cx cy [cz]]' "
                   "a line), relative to the scene's folder, numbering the nodes of all "
                   "structures; required unless a structure gives its Beam File",
                   Teuchos::rcp(new Teuchos::FileNameValidator(false)));
        valid->set("Uniform Rigidity", -1.0,
                   "IBAMR's uniform_beam_bend_rigidity: when >= 0, the rigidity of every beam "
                   "(mesh-dependent: EI / ds^3); negative: each beam's own",
                   Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>()));
        return valid;
      },
      [](const EffectContext& c) { return std::make_unique<Beams>(c); }};
  // The beams are read before the network is distributed, as their nodes are coupled: each rank
  // a block of each file's records, which the distribution deals to the owners of their nodes.
  registration.stencil = [](const EffectInput& input) {
    const auto files = nodeFiles(input, "File", "Beam File");
    if (files.empty())
      throw InputError(input.origin +
                       "/File: a .beam file is required (or a structure's Beam File)");
    const double uniform = input.params.get<double>("Uniform Rigidity");
    const auto& comm = *input.comm;
    Stencil stencil{3, {}, 4, {}, {}};
    std::int64_t before = 0;  // the beams of the files before
    for (const auto& file : files) {
      const auto block = io::readRecordBlock(file.path, io::RecordReader::Kind::Beams,
                                             file.numNodes, comm, input.warnings);
      long long zero = 0;
      for (std::size_t b = 0; b < block.values.size() / block.width; ++b) {
        const double* beam = &block.values[block.width * b];  // prev curr next rigidity c
        for (int a = 0; a < 3; ++a)
          stencil.nodes.push_back(file.firstNode + static_cast<std::int64_t>(beam[a]));
        const double rigidity = uniform >= 0 ? uniform : beam[3];
        zero += rigidity == 0.0;
        stencil.values.insert(stencil.values.end(), {rigidity, beam[4], beam[5], beam[6]});
        stencil.groups.push_back(before + block.first + static_cast<std::int64_t>(b));
      }
      before += block.count;
      long long zeros = 0;
      Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, zero, Teuchos::outArg(zeros));
      auto warning = io::zeroValuesWarning(file.path, zeros, block.count, "beams", "rigidity",
                                           "; Uniform Rigidity gives them one");
      if (!warning.empty() && input.warnings && comm.getRank() == 0)
        input.warnings->push_back(std::move(warning));
    }
    return stencil;
  };
  return registration;
}

Beams::Beams(const EffectContext& context)
    : layout_(buildStencilLayout(context.localStencil, context.graph)),
      rigidity_("hooke::Beams::rigidity", context.localStencil.groups.size()),
      curvature_("hooke::Beams::curvature", context.localStencil.groups.size()),
      numOwned_(context.local.numOwnedNodes()) {
  auto c = Kokkos::create_mirror_view(rigidity_);
  auto kappa = Kokkos::create_mirror_view(curvature_);
  const auto& groups = context.localStencil.groups;
  const auto& values = context.stencil.values;
  for (size_t g = 0; g < groups.size(); ++g) {
    c(g) = values[4 * groups[g]];
    for (int a = 0; a < 3; ++a) kappa(g, a) = values[4 * groups[g] + 1 + a];
  }
  Kokkos::deep_copy(rigidity_, c);
  Kokkos::deep_copy(curvature_, kappa);
}

void Beams::assemble(const AssemblyTargets& t) const {
  const BeamAssembly kernel{t.positions, t.residual, t.magnitude, t.values, t.layout,
                            layout_,     rigidity_,  curvature_,  t.h2};
  Kokkos::parallel_for("hooke::Beams::assemble", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
                       kernel);
}

double Beams::energy(const ConstDofView& x, double) const {
  // Each beam is counted once: by the owner of its first node (its membership of place 0).
  const auto beams = layout_;
  const auto c = rigidity_;
  const auto curvature = curvature_;
  double total = 0;
  Kokkos::parallel_reduce(
      "hooke::Beams::energy", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned_),
      KOKKOS_LAMBDA(const LocalOrdinal k, double& sum) {
        for (LocalOrdinal m = beams.start(k); m < beams.start(k + 1); ++m) {
          if (beams.role(m) != 0) continue;
          double d[3];
          bending(x, beams, curvature, beams.group(m), d);
          sum += 0.5 * c(beams.group(m)) * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        }
      },
      total);
  return total;
}

}  // namespace hooke
