// The <parameter> table (parameter_table.hpp). Codes and defaults: DualSPHysics's
// doc/xml_format/_FmtXML__Parameters.xml and JSph::LoadConfigParameters (v5.4); where this
// solver's default differs from DualSPHysics's (StepAlgorithm, RigidAlgorithm), the entry says so.
#include "parameter_table.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/core.h>

#include "case_parts.hpp"

namespace wavetank::solver::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// store_code / load_code of an enum or bool member whose `stored` values are its own.
template <auto Member>
void store(Parameters& p, int v) {
  using T = std::remove_reference_t<decltype(p.*Member)>;
  p.*Member = static_cast<T>(v);
}
template <auto Member>
int load(const Parameters& p) {
  return static_cast<int>(p.*Member);
}

// Custom steps.
void mark_density_dt(ParameterInput& in) { in.ctx.density_dt_given = true; }

/// DeltaSPH, the older spelling of Molteni's term: DensityDT 1 with that delta, unless a
/// DensityDT key came before it.
void delta_sph(ParameterInput& in) {
  if (in.value > 0 && !in.ctx.density_dt_given) {
    in.ctx.out.parameters.density_dt = DensityDiffusion::molteni;
    in.ctx.out.parameters.density_dt_value = in.value;
  }
}

/// RigidAlgorithm 1 (SPH) adds body-wall and body-body SPH contact, which is not modelled
/// here (only the fluid acts on bodies): said as a warning.
void rigid_algorithm(ParameterInput& in) {
  if (in.value == 1)
    in.ctx.out.warnings.push_back(
        in.ctx.src.where(in.node) +
        ": RigidAlgorithm 1: floating bodies feel the fluid only; contact of a body with walls "
        "or other bodies is not modelled");
}

/// VerletSteps counts steps: a fraction would be silently rounded, so it is refused.
void whole_verlet_steps(ParameterInput& in) {
  if (in.value != std::floor(in.value) || in.value > 1e9)
    in.bad("must be a whole number of steps (>= 1, at most 1e9), got " +
           fmt::format("{}", in.value));
}

/// XPeriodicIncY ...: the key's presence makes the axis periodic (JSph::LoadCaseConfig); its
/// value is the shift of the other coordinate across the period.
template <std::size_t Axis, std::size_t Other>
void periodic(ParameterInput& in) {
  Parameters& p = in.ctx.out.parameters;
  p.periodic[Axis] = true;
  p.periodic_increment[Axis][Other] = in.value;
}

constexpr ParameterChoice kBoundary[] = {{1, "DBC", int(BoundaryMethod::dbc)},
                                         {2, "mDBC", int(BoundaryMethod::mdbc)}};
constexpr ParameterChoice kMdbcCorrector[] = {{0, "mDBC before the predictor only", 0},
                                              {1, "both stages", 1}};
constexpr ParameterChoice kSlipMode[] = {{1, "wall velocity", int(SlipMode::vel0)},
                                         {2, "no-slip", int(SlipMode::no_slip)},
                                         {3, "free-slip", int(SlipMode::free_slip)}};
constexpr ParameterChoice kStep[] = {{1, "Verlet", int(StepAlgorithm::verlet)},
                                     {2, "symplectic", int(StepAlgorithm::symplectic)}};
constexpr ParameterChoice kKernel[] = {{1, "cubic spline", int(KernelType::cubic_spline)},
                                       {2, "Wendland", int(KernelType::wendland)}};
constexpr ParameterChoice kViscoTreatment[] = {
    {1, "artificial viscosity", int(ViscoTreatment::artificial)},
    {2, "laminar + SPS", int(ViscoTreatment::laminar_sps)}};
constexpr ParameterChoice kDensityDt[] = {
    {0, "none", int(DensityDiffusion::none)},
    {1, "Molteni", int(DensityDiffusion::molteni)},
    {2, "Fourtakas", int(DensityDiffusion::fourtakas)},
    {3, "Fourtakas full", int(DensityDiffusion::fourtakas_full)}};
constexpr ParameterChoice kShifting[] = {
    {0, "none", 0},
    {1, "ignore boundaries", 1},
    {2, "ignore fixed boundaries", 2},
    {3, "full", 3},
    {4, "advanced", 4,
     "advanced shifting (4, DualSPHysics v5.4's ShiftAdv*) is not supported (use 0 to 3)"}};
constexpr ParameterChoice kRigid[] = {{0, "free", 0},
                                      {1, "SPH", 1},
                                      {2, "DEM", 2, "DEM (2) is not supported (use 0 or 1)"},
                                      {3, "Chrono", 3, "Chrono (3) is not supported (use 0 or 1)"}};
constexpr ParameterChoice kDtAll[] = {{0, "fluid and floating particles", 0},
                                      {1, "all particles", 1}};
constexpr ParameterChoice kOffOnly[] = {{0, "off", 0}, {1, "on", 1, "not supported"}};

using T = ParameterType;

constexpr ParameterSpec kTable[] = {
    {.key = "Boundary",
     .type = T::code,
     .default_text = "1",
     .doc = "boundary condition: DBC or mDBC (English et al. 2022)",
     .choices = kBoundary,
     .store_code = store<&Parameters::boundary>,
     .load_code = load<&Parameters::boundary>},
    {.key = "MDBCCorrector",
     .type = T::code,
     .default_text = "0",
     .doc = "the mDBC ghost-node pass also before the symplectic corrector's interaction",
     .choices = kMdbcCorrector,
     .store_code = store<&Parameters::mdbc_corrector>,
     .load_code = load<&Parameters::mdbc_corrector>},
    {.key = "SlipMode",
     .type = T::code,
     .default_text = "1",
     .doc = "the velocity mDBC walls show the fluid (mDBC only)",
     .choices = kSlipMode,
     .store_code = store<&Parameters::slip>,
     .load_code = load<&Parameters::slip>},
    {.key = "NoPenetration",
     .type = T::flag,
     .default_text = "0",
     .doc = "fluid at an mDBC wall loses its approach velocity (SlipMode 2 or 3 only)",
     .flag_member = &Parameters::no_penetration},
    {.key = "StepAlgorithm",
     .type = T::code,
     .default_text = "2",
     .doc = "time integration (DualSPHysics's default is 1, Verlet)",
     .choices = kStep,
     .store_code = store<&Parameters::step>,
     .load_code = load<&Parameters::step>},
    {.key = "VerletSteps",
     .type = T::real,
     .default_text = "40",
     .doc = "Verlet: every this many steps one is an Euler step (StepAlgorithm 1 only)",
     .lo = 1,
     .real_member = &Parameters::verlet_steps,
     .custom = whole_verlet_steps},
    {.key = "Kernel",
     .type = T::code,
     .default_text = "2",
     .doc = "smoothing kernel",
     .choices = kKernel,
     .store_code = store<&Parameters::kernel>,
     .load_code = load<&Parameters::kernel>},
    {.key = "ViscoTreatment",
     .type = T::code,
     .default_text = "1",
     .doc =
         "viscosity model: artificial (Monaghan 1992) or laminar + SPS (Dalrymple & Rogers 2006)",
     .choices = kViscoTreatment,
     .store_code = store<&Parameters::visco_treatment>,
     .load_code = load<&Parameters::visco_treatment>},
    {.key = "Visco",
     .type = T::real,
     .default_text = "0.01",
     .unit = "- or m^2/s",
     .doc = "ViscoTreatment 1: artificial viscosity alpha [-]; 2: kinematic viscosity [m^2/s]",
     .lo = 0,
     .real_member = &Parameters::visco},
    {.key = "ViscoBoundFactor",
     .type = T::real,
     .default_text = "1",
     .doc = "multiplies Visco in fluid-boundary pairs",
     .lo = 0,
     .real_member = &Parameters::visco_bound_factor},
    {.key = "DensityDT",
     .type = T::code,
     .default_text = "0",
     .doc = "density diffusion term",
     .choices = kDensityDt,
     .store_code = store<&Parameters::density_dt>,
     .load_code = load<&Parameters::density_dt>,
     .custom = mark_density_dt},
    {.key = "DensityDTvalue",
     .type = T::real,
     .default_text = "0.1",
     .doc = "density diffusion coefficient delta",
     .lo = 0,
     .real_member = &Parameters::density_dt_value},
    {.key = "DeltaSPH",
     .type = T::real,
     .default_text = "0",
     .doc = "older spelling of Molteni's term: DensityDT 1 with this delta, unless DensityDT "
            "came first",
     .lo = 0,
     .custom = delta_sph},
    {.key = "Shifting",
     .type = T::code,
     .default_text = "0",
     .doc = "particle shifting (Lind et al. 2012; physics/shifting.hpp)",
     .choices = kShifting,
     .store_code = store<&Parameters::shifting>,
     .load_code = load<&Parameters::shifting>},
    {.key = "ShiftCoef",
     .type = T::real,
     .default_text = "-2",
     .doc = "A of the shift dr = A h |u| dt grad C",
     .hi = 0,
     .real_member = &Parameters::shift_coef},
    {.key = "ShiftTFS",
     .type = T::real,
     .default_text = "0",
     .doc = "free-surface threshold of div r (0: not used); below 2 in 2D",
     .lo = 0,
     .hi = 3,
     .hi_open = true,
     .real_member = &Parameters::shift_tfs},
    {.key = "RigidAlgorithm",
     .type = T::code,
     .default_text = "0",
     .doc = "floating-body interaction; 1 warns that body contact is not modelled "
            "(DualSPHysics's default is 1)",
     .choices = kRigid,
     .custom = rigid_algorithm},
    {.key = "FtPause",
     .type = T::real,
     .default_text = "0",
     .unit = "s",
     .doc = "floating bodies held still until this time",
     .lo = 0,
     .real_member = &Parameters::ft_pause},
    {.key = "CoefDtMin",
     .type = T::real,
     .default_text = "0.05",
     .doc = "DtMin = CoefDtMin h / c0 unless DtMin is given",
     .lo = 0,
     .real_member = &Parameters::coef_dt_min},
    {.key = "DtIni",
     .type = T::real,
     .default_text = "0",
     .unit = "s",
     .doc = "initial time step (0: h / c0)",
     .lo = 0,
     .real_member = &Parameters::dt_ini},
    {.key = "DtMin",
     .type = T::real,
     .default_text = "0",
     .unit = "s",
     .doc = "smallest time step (0: CoefDtMin h / c0)",
     .lo = 0,
     .real_member = &Parameters::dt_min},
    {.key = "DtFixed",
     .type = T::real,
     .default_text = "0",
     .unit = "s",
     .doc = "fixed time step (0: variable)",
     .lo = 0,
     .real_member = &Parameters::dt_fixed},
    {.key = "DtFixedFile",
     .type = T::text,
     .default_text = "NONE",
     .doc = "time steps from a file",
     .refusal = "dt from a file is not supported (use NONE)"},
    {.key = "DtAllParticles",
     .type = T::code,
     .default_text = "0",
     .doc = "the time step's largest speed from the fluid and floating particles, or from all",
     .choices = kDtAll,
     .store_code = store<&Parameters::dt_all_particles>,
     .load_code = load<&Parameters::dt_all_particles>},
    {.key = "TimeMax",
     .type = T::real,
     .default_text = "1",
     .unit = "s",
     .doc = "simulated time",
     .lo = 0,
     .lo_open = true,
     .checked_after_block = true,
     .real_member = &Parameters::time_max},
    {.key = "TimeOut",
     .type = T::real,
     .default_text = "0.01",
     .unit = "s",
     .doc = "output interval",
     .lo = 0,
     .lo_open = true,
     .checked_after_block = true,
     .real_member = &Parameters::time_out},
    {.key = "PartsOutMax",
     .type = T::real,
     .default_text = "1",
     .doc = "fraction of the fluid particles that may be excluded before the run stops",
     .lo = 0,
     .hi = 1,
     .real_member = &Parameters::parts_out_max},
    {.key = "MinFluidStop",
     .type = T::real,
     .default_text = "0",
     .doc = "the run ends once fewer than this fraction of the initial fluid is left (0: never)",
     .lo = 0,
     .hi = 1,
     .real_member = &Parameters::min_fluid_stop},
    {.key = "RhopOutMin",
     .type = T::real,
     .default_text = "700",
     .unit = "kg/m^3",
     .doc = "a fluid particle below this density is excluded",
     .alias = "RhoOutMin",
     .lo = 0,
     .real_member = &Parameters::rho_out_min},
    {.key = "RhopOutMax",
     .type = T::real,
     .default_text = "1300",
     .unit = "kg/m^3",
     .doc = "a fluid particle above this density is excluded",
     .alias = "RhoOutMax",
     .lo = 0,
     .real_member = &Parameters::rho_out_max},
    {.key = "XPeriodicIncY",
     .unit = "m",
     .doc = "x periodic; y shift across the period",
     .custom = periodic<0, 1>},
    {.key = "XPeriodicIncZ",
     .unit = "m",
     .doc = "x periodic; z shift across the period",
     .custom = periodic<0, 2>},
    {.key = "YPeriodicIncX",
     .unit = "m",
     .doc = "y periodic; x shift across the period",
     .custom = periodic<1, 0>},
    {.key = "YPeriodicIncZ",
     .unit = "m",
     .doc = "y periodic; z shift across the period",
     .custom = periodic<1, 2>},
    {.key = "ZPeriodicIncX",
     .unit = "m",
     .doc = "z periodic; x shift across the period",
     .custom = periodic<2, 0>},
    {.key = "ZPeriodicIncY",
     .unit = "m",
     .doc = "z periodic; y shift across the period",
     .custom = periodic<2, 1>},
    {.key = "XYPeriodic",
     .type = T::code,
     .default_text = "0",
     .doc = "older periodic flag (use the *PeriodicInc* keys)",
     .choices = kOffOnly},
    {.key = "XZPeriodic",
     .type = T::code,
     .default_text = "0",
     .doc = "older periodic flag (use the *PeriodicInc* keys)",
     .choices = kOffOnly},
    {.key = "YZPeriodic",
     .type = T::code,
     .default_text = "0",
     .doc = "older periodic flag (use the *PeriodicInc* keys)",
     .choices = kOffOnly},
    {.key = "Symmetry",
     .type = T::code,
     .default_text = "0",
     .doc = "symmetry plane y = 0",
     .choices = kOffOnly},
    {.key = "IncZ",
     .type = T::real,
     .default_text = "0",
     .doc = "older growth of the domain's top, a fraction of the particles' height "
            "(DualSPHysics v5.0: deprecated, <simulationdomain> posmax z=\"default + "
            "100 IncZ %\"); not with <simulationdomain>",
     .lo = 0,
     .real_member = &Parameters::inc_z},
    {.key = "DomainFixed",
     .type = T::refused,
     .doc = "older domain keys (DomainFixedXmin ...)",
     .prefix = true,
     .refusal = "deprecated; use <simulationdomain>"},
    {.key = "SavePosDouble", .type = T::ignored, .doc = "output precision"},
    {.key = "PosDouble", .type = T::ignored, .doc = "output precision"},
    {.key = "ShiftAdv",
     .type = T::ignored,
     .doc = "advanced shifting's options (Shifting 4 is refused)",
     .prefix = true},
    {.key = "FtIgnoreRadius", .type = T::ignored, .doc = "a floating option of DualSPHysics"},
    {.key = "WrnPartsOut", .type = T::ignored, .doc = "DualSPHysics's warning threshold"},
};

std::string number_text(double v) { return fmt::format("{}", v); }

}  // namespace

std::span<const ParameterSpec> parameter_table() { return kTable; }

const ParameterSpec* find_parameter(std::string_view key) {
  for (const ParameterSpec& s : kTable)
    if (s.matches(key)) return &s;
  return nullptr;
}

const ParameterChoice* ParameterSpec::choice(int code) const {
  for (const ParameterChoice& c : choices)
    if (c.code == code) return &c;
  return nullptr;
}

void apply_parameter_defaults(Parameters& p) {
  for (const ParameterSpec& s : kTable) {
    if (s.default_text == "-") continue;
    const std::string d(s.default_text);
    if (s.real_member) p.*s.real_member = std::stod(d);
    if (s.flag_member) p.*s.flag_member = d == "1";
    if (s.store_code) s.store_code(p, s.choice(std::stoi(d))->stored);
  }
}

std::string describe_allowed(const ParameterSpec& s) {
  switch (s.type) {
    case ParameterType::real: {
      const std::string unit = s.unit == "-" ? "" : fmt::format(" {}", s.unit);
      const bool low = s.lo > -kInf, high = s.hi < kInf;
      if (!low && !high) return "any number";
      if (low && high && s.lo == s.hi) return fmt::format("{}{} only", number_text(s.lo), unit);
      if (low && high)
        return fmt::format("in {}{}, {}{}{}", s.lo_open ? "(" : "[", number_text(s.lo),
                           number_text(s.hi), s.hi_open ? ")" : "]", unit);
      if (low) return fmt::format("{} {}{}", s.lo_open ? ">" : ">=", number_text(s.lo), unit);
      return fmt::format("{} {}{}", s.hi_open ? "<" : "<=", number_text(s.hi), unit);
    }
    case ParameterType::code: {
      std::vector<std::string> ok;
      for (const ParameterChoice& c : s.choices)
        if (c.refusal.empty()) ok.push_back(fmt::format("{} ({})", c.code, c.label));
      std::string out;
      for (std::size_t i = 0; i < ok.size(); ++i)
        out += (i == 0 ? "" : i + 1 == ok.size() ? " or " : ", ") + ok[i];
      return out;
    }
    case ParameterType::flag:
      return "true/false/1/0";
    case ParameterType::text:
      return fmt::format("{} only", s.default_text);
    case ParameterType::refused:
      return "none";
    case ParameterType::ignored:
      return "any (not read)";
  }
  return {};
}

}  // namespace wavetank::solver::detail
