// Plugin "drag_laws": the interphase drag closures of MFIX-style CFD-DEM (docs/theory.md §4).
#include "beetstra.hpp"
#include "di_felice.hpp"
#include "gidaspow.hpp"
#include "koch_hill.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "schiller_naumann.hpp"
#include "syamlal_obrien.hpp"
#include "wen_yu.hpp"

namespace quicksand::drag {
namespace {

void register_into(Registrar& r) {
  r.add<DragLaw, SyamlalOBrien>(
      {"syamlal_obrien",
       "Syamlal-O'Brien: Dalla Valle drag at Re/V_r, exactly as MFIX (c1, d1)",
       plugin_schemas::schema("drag/syamlal_obrien"),
       {"Syamlal & O'Brien (1988) Int. J. Multiphase Flow 14:473",
        "Garg, Galvin, Li & Pannala (2012) Powder Technol. 220:122 (MFIX-DEM)"}});
  r.add<DragLaw, DiFelice>(
      {"di_felice",
       "Di Felice: Dalla Valle drag at the superficial velocity times eps^-chi, no pressure part",
       plugin_schemas::schema("drag/di_felice"),
       {"Di Felice (1994) Int. J. Multiphase Flow 20:153"}});
  r.add<DragLaw, WenYu>({"wen_yu",
                         "Wen-Yu: Schiller-Naumann drag times eps^-2.65 (dilute suspensions)",
                         plugin_schemas::schema("drag/wen_yu"),
                         {"Wen & Yu (1966) Chem. Eng. Prog. Symp. Ser. 62:100"}});
  r.add<DragLaw, Gidaspow>(
      {"gidaspow",
       "Gidaspow: Ergun at eps <= 0.8, Wen-Yu above, or their arctan blend",
       plugin_schemas::schema("drag/gidaspow"),
       {"Gidaspow (1994) Multiphase Flow and Fluidization, Academic Press",
        "Ergun (1952) Chem. Eng. Prog. 48:89", "Wen & Yu (1966) Chem. Eng. Prog. Symp. Ser. 62:100",
        "Lathouwers & Bellan (2000) NREL/CP-570-28890 (blend, as cited by MFIX)"}});
  r.add<DragLaw, Beetstra>(
      {"beetstra",
       "Beetstra-van der Hoef-Kuipers (BVK), monodisperse lattice-Boltzmann fit",
       plugin_schemas::schema("drag/beetstra"),
       {"Beetstra, van der Hoef & Kuipers (2007) AIChE J. 53:489"}});
  r.add<DragLaw, KochHill>(
      {"koch_hill",
       "Koch-Hill: Hill-Koch-Ladd lattice-Boltzmann fit, Benyahia's extension (MFIX)",
       plugin_schemas::schema("drag/koch_hill"),
       {"Hill, Koch & Ladd (2001) J. Fluid Mech. 448:213 and 448:243",
        "Benyahia, Syamlal & O'Brien (2006) Powder Technol. 162:166"}});
  r.add<DragLaw, SchillerNaumann>(
      {"schiller_naumann",
       "Schiller-Naumann drag of an isolated sphere (no voidage function)",
       plugin_schemas::schema("drag/schiller_naumann"),
       {"Schiller & Naumann (1933) Z. Ver. Dtsch. Ing. 77:318"}});
}

const PluginDescriptor descriptor =
    make_plugin_descriptor("drag_laws", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::drag

QUICKSAND_EXPORT_PLUGIN(quicksand::drag::descriptor)
