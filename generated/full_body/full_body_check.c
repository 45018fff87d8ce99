/* GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/check.c.j2
 * for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
 * Edit the chain file or the template and regenerate (gidsym generate) instead. */
/* Self-test of this folder (make check): on 4 deterministic frames (example_input.csv's,
 * quaternions normalised, their rates made consistent with |q| = 1) and the BSPs below,
 *   full_body_jacobian_bsp: every column against central finite differences of full_body_batch,
 *   full_body_jacobian_kinematics: every column against central finite differences of full_body_batch,
 *   full_body_jacobian_loads: every column against central finite differences of full_body_batch,
 *   full_body_regressor: Y pi + W_loads against the wrench of full_body_batch (pi from the BSPs),
 * printing one line per check; exit status 0 when all pass, 1 otherwise. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "full_body.h"
#include "full_body_derivatives.h"

#define GIDSYM_T 4
#define GIDSYM_ROWS 90
/* central differences: step cbrt(DBL_EPSILON) * max(1, |x|); a column passes when
 * max |J - difference| <= GIDSYM_FD_TOL * max(1, max |J|, max |W|) */
#define GIDSYM_FD_STEP 6.0554544523933395e-06
#define GIDSYM_FD_TOL 1e-8
/* W = Y pi + W_loads holds to rounding for unit quaternions with consistent rates */
#define GIDSYM_PI_TOL 1e-12

static const double gidsym_x_p[180] = {
  0.799193373, -0.727369013, 0.0884754654, -0.636572833, 0.980437529, 0.451975919,
  -0.458900099, 0.261144464, -0.106056238, 0.190872098, 0.230996386, 0.144424071,
  -0.595270679, -0.701729417, -0.587467546, 0.949223205, -0.0599699801, -0.358199124,
  -0.798849393, 0.841991472, 0.82873573, -0.890849665, 0.903377076, -0.866677752,
  -0.958509375, 0.157125537, 0.01424279, 0.411590211, -0.680055101, 0.299638061,
  -0.412762991, -0.211601583, -0.579344919, -0.336756382, -0.132687703, 0.14757043,
  0.131663965, -0.433258323, 0.668985721, 0.505559528, -0.919080204, -0.516715766,
  0.92611371, -0.382884185, -0.0504211717, 0.579156937, 0.493339663, 0.847824539,
  0.0421561356, -0.261730074, -0.99713396, 0.703771332, 0.413490583, 0.191801154,
  -0.553880264, 0.841826763, 0.0379381575, -0.666439813, 0.415043076, -0.880049925,
  -0.295756355, -0.725120999, 0.429097707, -0.954736552, -0.126198052, 0.540380974,
  0.522549674, -0.857237657, -0.477162951, 0.876532533, -0.0968095771, 0.377336556,
  -0.516992399, -0.826897521, -0.371211863, 0.800387678, 0.216202471, -0.430239286,
  0.485306792, 0.571450099, 0.559353799, -0.733008086, -0.651395981, -0.747624517,
  -0.210909393, -0.917505755, -0.751885743, 0.36891756, 0.897165419, -0.960255818,
  0.138223388, -0.0957969643, -0.0159907311, -0.0704856467, -0.598952986, -0.146610575,
  -0.550019477, -0.247850549, 0.0105470328, 0.748905969, -0.461629819, -0.995005682,
  -0.841226757, -0.555214175, -0.746841042, -0.137399582, 0.526245297, -0.204931354,
  -0.216684996, -0.70284795, -0.412444132, -0.241045819, -0.844406552, -0.114686327,
  -0.676053361, -0.136816924, -0.180209907, 0.142472517, -0.166751361, 0.876975692,
  0.647618122, 0.759658067, 0.239362495, 0.289787804, 0.82346451, -0.748035289,
  -0.762430319, 0.439025733, -0.369550538, 0.843366625, 0.73523089, 0.695658971,
  -0.940298399, 0.460959501, -0.663224376, 0.262457031, -0.406941156, -0.725947223,
  0.696956349, 0.806857753, 0.765278735, -0.768219106, 0.549778257, 0.656248526,
  0.313301867, -0.275836382, -0.0720739293, 0.703629594, -0.284835884, 0.164963981,
  -0.155406632, -0.578208312, -0.474129101, 0.707002543, 0.431314257, 0.998157389,
  -0.37417046, 0.00432420426, -0.699405327, -0.630423102, 0.51692501, 0.924418592,
  0.828347953, -0.588394106, -0.149436076, -0.463521908, 0.475083281, 0.526985696,
  -0.769657021, -0.657529512, 0.11978034, 0.944370329, -0.871520685, -0.718660135,
  -0.411952152, -0.801079065, -0.00204561811, -0.418055195, 0.285572666, 0.133828744
};
static const double gidsym_x_pddot[180] = {
  -3.67464503, 9.86051183, -3.30670702, -8.77999283, 7.82846697, 4.02700284,
  7.17782235, 8.47682476, 7.17495555, 3.27947546, -3.13449917, 1.44712386,
  8.5557316, -6.40519617, -3.15269388, 0.236120987, -3.02181778, 2.19130685,
  8.6272717, 2.2874161, -5.65905, -6.71646084, -9.00493533, -7.34009745,
  -7.91734124, 5.05988774, 2.17902751, -6.71597087, 7.76785153, -5.33207081,
  -6.44046567, 7.49806755, -7.09883161, -5.31121586, -1.99053503, 0.64656666,
  -6.75825992, -7.58729805, -9.41970572, 9.72909442, 0.382935763, -0.39350409,
  0.586549591, -8.88098493, -5.73242479, -5.88476831, 0.0357129005, 9.81786233,
  -5.03878147, -6.02686993, 1.1630418, -9.00921016, 7.28555001, -1.94511128,
  -4.21931668, 0.167513411, 3.42710616, -1.49530705, -7.15234627, -5.64825127,
  1.85782817, -9.05632741, -1.81470185, 3.93476175, -0.54791439, 7.73251716,
  2.75744219, -3.18767123, -4.37612915, -9.75982744, 7.89724461, -9.88530055,
  7.73178146, 6.20423617, -0.173765065, -0.489686066, -3.28833086, -6.2177195,
  -8.57335531, 3.82636295, 5.4572357, 2.62156905, 3.18325288, -0.362053657,
  0.791101311, -7.15022882, -1.46116274, -1.49081671, 9.82538178, 4.68548685,
  4.13484228, 1.53770665, 0.0857867176, -8.31848043, 5.46161813, -0.887591429,
  -5.90724188, -8.87731024, -0.219469188, 7.99637264, 8.50867939, -9.39642163,
  4.88123197, -1.31912317, 7.38756788, -9.23930883, -0.659463839, 0.0399410289,
  8.63109498, -0.464945888, -3.69910935, -0.343692628, 9.11680252, 7.61049732,
  -8.61135554, 6.29849447, 5.74486854, -9.09271528, -5.26905536, 7.1587847,
  6.49834596, -9.08711778, -9.98994168, -4.62490748, -8.51511362, 1.89648511,
  5.19900421, -6.98213758, -3.11398231, 3.21001766, 5.67431657, -6.6051524,
  -6.9860738, -7.4761838, 4.2260401, 2.1025694, -9.66734098, 3.75695515,
  1.24979203, -6.65546427, -3.67805548, -5.01079055, 9.34696693, -7.48982036,
  -0.0877707165, 2.0087845, 4.51545851, -0.427553502, -4.84448956, 4.09507595,
  9.96226511, 5.7446116, -0.815582721, -4.47625938, -2.59656488, -8.16799927,
  6.60401341, -5.34713437, 0.931621113, -9.90691651, -2.06343009, 0.451195097,
  1.981719, -1.73867722, 5.1165932, -4.02342885, -5.92418446, -3.66754503,
  -2.96789419, -3.24014823, 4.29821695, 0.512419465, -2.76473781, -0.414750777,
  -5.60071513, 9.25333644, 5.09127921, 8.3493586, 9.21417124, -1.73241353
};
static const double gidsym_x_q[240] = {
  0.228045941, 0.708926156, 0.556382991, 0.368587468, -0.274448113, -0.56133714,
  0.776975822, 0.0767295267, 0.110576288, -0.254893753, 0.842757601, 0.461044125,
  0.0155741859, -0.250678497, 0.899174163, -0.358334424, -0.227555234, 0.878158308,
  0.297782966, 0.297290946, 0.379874117, 0.346153488, -0.0460338872, 0.856594594,
  -0.317608866, 0.76576858, -0.354246542, -0.432703683, -0.668977258, -0.66865109,
  -0.250163103, 0.206866067, -0.674294995, -0.69080063, -0.0110545354, 0.260765309,
  -0.0221530194, -0.816718821, -0.432231059, 0.381648952, -0.657461428, -0.161089097,
  -0.565911963, -0.470678684, 0.145374807, -0.26393277, 0.936502094, 0.179358542,
  0.524588694, -0.372470193, -0.763340226, 0.0581752222, -0.282654262, 0.906350688,
  0.0285672401, -0.312760151, -0.134707296, 0.0429958928, -0.411281976, -0.90047345,
  -0.537933012, -0.65326381, 0.207294556, 0.490819148, -0.696841878, 0.123888375,
  0.00260237917, 0.706439166, 0.504703245, 0.673882952, 0.506651816, -0.185634961,
  0.296304572, 0.758494612, -0.414939731, 0.405850397, -0.74353066, -0.205660426,
  -0.62659569, -0.110651654, 0.482062584, -0.480411453, 0.572462672, 0.457282178,
  0.199233708, 0.285690103, -0.861929751, 0.368461936, 0.115127542, 0.349656789,
  0.182570328, 0.911676398, -0.237028237, 0.121443346, -0.855886264, -0.443314596,
  -0.640874533, -0.304600482, -0.497067678, -0.499421768, 0.420909287, -0.659736111,
  0.0313586205, 0.621771882, -0.0187371983, 0.903662136, 0.33239044, 0.26937011,
  0.261578715, 0.811652375, 0.401507005, -0.334049582, -0.308307208, -0.883761372,
  0.121034418, 0.330549803, -0.00138926659, 0.599746403, 0.611627552, -0.515959359,
  -0.61149384, -0.0696440645, -0.605464791, 0.504616067, -0.180992342, 0.630173446,
  -0.720616336, -0.225466842, -0.662746218, -0.13975525, -0.148110026, -0.720624272,
  0.806510613, -0.538871881, -0.113878991, 0.214916965, -0.241755766, -0.3735568,
  0.589810282, -0.673894129, 0.586565171, 0.437683968, -0.678097581, -0.0675108492,
  -0.00408865748, 0.446820858, 0.190563474, 0.874082356, 0.962461316, 0.130640346,
  0.0408033184, -0.234385161, 0.579354127, -0.628823142, -0.518516949, 0.00839192884,
  0.179674371, 0.0841570108, -0.845835984, -0.495172905, 0.521299617, -0.29654103,
  0.794230985, 0.097505226, 0.11787819, -0.173941284, -0.103767995, 0.972152954,
  0.580644664, 0.602928977, 0.505370539, 0.209592561, 0.474012279, -0.119507421,
  -0.870658474, 0.0546274456, -0.0554784413, -0.50850367, -0.798129877, 0.318331366,
  -0.453813321, -0.708071424, 0.290467175, 0.456417735, -0.447099595, -0.180863217,
  -0.623397256, -0.615439932, 0.59428395, -0.468595759, 0.644669548, 0.107915591,
  -0.537301454, -0.0125948516, -0.433150797, 0.723552973, -0.0644295092, 0.564808297,
  0.740029371, 0.359439781, 0.0119694754, -0.198524084, 0.483744875, 0.852312042,
  -0.111996936, -0.620903401, 0.774025711, -0.0531022807, -0.736607172, -0.167750216,
  -0.204069183, -0.622595782, -0.418096272, -0.615846388, 0.612181432, 0.266763243,
  0.236330622, -0.597550297, -0.453653452, 0.617478765, -0.752470791, 0.357020419,
  -0.338837885, -0.437622003, 0.784058951, -0.157927852, -0.333383666, 0.499164989,
  0.0684447522, 0.492209666, -0.84954895, -0.176950676, -0.0334474817, -0.842079773,
  -0.476016619, -0.251378402, -0.556716325, -0.264373995, 0.0861667661, 0.782782609
};
static const double gidsym_x_qdot[240] = {
  0.514035779, -0.651796383, -0.0466707348, 1.00605302, 0.174218838, -0.597550582,
  -0.402083071, 0.323154888, -1.59959968, -0.597926428, 0.071021772, -0.0767476535,
  0.872086593, -1.10924275, -0.628876849, -0.764158987, 0.301080666, 0.615241151,
  -1.17297081, -0.411973255, 1.04277223, -0.411109476, 0.034585744, -0.294448607,
  -1.85766456, -0.32734363, 0.0474850214, 0.745359642, -0.942923137, 0.857148976,
  0.633561433, 0.487432077, -0.507735398, -0.0215400582, 0.100759483, -1.36570879,
  -0.333934088, 0.688251588, -0.521677786, 0.862638385, -0.516695122, -0.0452427611,
  0.325587, 0.345759549, -0.149118452, -0.126543621, -0.156841548, 0.753582705,
  0.445813014, 0.379118981, 0.0353304685, -1.1291539, -0.227943196, -0.206036791,
  -0.126529675, -0.402631455, 1.83493685, -0.314990004, -0.991909792, 0.163505055,
  0.106102398, -0.0443524967, 1.26233522, -0.47588428, 0.776364219, 0.634775454,
  0.403098349, 0.653011339, 0.408097368, -0.762505542, 0.100091187, -1.38529961,
  -1.35270222, -0.183859992, -0.757591157, 0.556643527, 0.210084813, 1.49833865,
  -0.754694663, 0.0771335803, 0.866899943, 0.847245424, 0.269168907, -0.360746124,
  0.957761777, 0.516164897, 0.143937959, -0.581382235, 0.767284042, 1.21922866,
  -1.35211092, -0.293735553, -0.184683119, 0.170992723, -0.49546535, 1.10215868,
  -1.04288859, 0.0251241566, 0.558411213, 0.767166683, -0.970181432, -1.01801504,
  -1.22532403, -0.361609204, -0.44571888, 0.471426766, -0.293691823, -1.25010784,
  -0.0219400163, 0.481770204, -0.136213144, 0.989674514, -0.923775765, 0.443025045,
  -0.507684599, 0.508755423, -0.508107472, -0.0779464375, 0.387472091, 0.370080326,
  0.871645244, 0.853494124, -0.840438903, 0.165651348, -0.517415185, 0.852475927,
  0.95445588, -0.252545435, 0.917213349, 0.0650973825, -1.28118206, -0.592849127,
  -0.513091402, -0.854366881, 1.15477724, 0.395149076, 0.240037412, 1.15782392,
  1.5107948, 0.594364698, -0.289195763, -1.20953364, -1.08509893, 0.544761514,
  1.40468485, -0.733502383, -0.344276873, 0.456586308, -0.014404877, -0.40985405,
  0.547072368, -0.192355366, 0.718771029, 0.219395236, 0.520088319, -1.04714336,
  -0.80884938, 0.0753214216, 0.336489645, -0.855470329, -0.154025267, 0.292980097,
  0.164892226, 0.371379245, 0.761617857, -0.961741825, 1.5432755, -0.0996984443,
  0.965532788, -1.33789966, 0.104407685, 0.922086373, -0.163324485, -0.643744702,
  0.0136116352, 0.225832042, -1.77713011, 0.579036142, -0.115251668, 0.326275718,
  0.606148711, 0.588340743, -0.0885095761, 1.57175039, -0.0201108539, 0.464998246,
  -1.02036684, 0.911517652, -0.724861507, 0.937671148, 1.4052493, -0.331362218,
  -0.194490031, -0.0826239792, 1.63196631, 0.831103067, 0.532418274, 0.309120743,
  -0.0539183284, -0.279293976, -1.60499989, 0.430203154, 0.263263895, -0.0266755194,
  0.543589312, 0.30451159, 0.322349736, -0.0083920247, -0.174140036, -0.406802854,
  -0.429899476, 0.456545498, 0.640268234, 0.388333017, 1.08134612, -0.581537281,
  -0.32274553, -0.434237803, 0.470809628, 0.0492002935, -0.603313431, -1.14975842,
  -0.787983964, 0.709487455, 0.280029914, -0.784841959, 1.05494418, 0.0164129964,
  -0.735732244, -0.0293525199, -0.23443945, 0.759325628, -0.992822115, 0.465837126,
  -0.837275265, 0.157103073, 0.525047147, 1.16383456, -0.375923279, 0.807864144
};
static const double gidsym_x_qddot[240] = {
  -14.1033638, 0.00454005278, 2.42031665, 0.44217764, -3.60126457, 1.22762348,
  -0.603547804, -6.30560829, -0.779272284, 13.0476763, -2.00344018, 4.71361649,
  -9.89804348, 7.81343692, -3.50363336, -6.39852463, 5.66616922, -0.649575779,
  0.508103534, -1.03017426, 4.29312332, 4.78988849, 9.99179423, -4.87185306,
  -3.54402597, -9.35660735, -0.66394103, -3.90173649, 4.40978938, 1.98650299,
  -0.491219616, 9.14912085, -0.982441196, 5.64271407, -5.77037934, 3.98125892,
  3.14655099, -5.96313117, 5.58109324, -10.4537662, -1.90695947, -5.4113444,
  -3.54769048, 9.83201245, -1.68518535, -1.63146307, 0.692999412, -8.16991609,
  -10.1362925, 3.14648951, -5.70017358, 8.92938539, 0.577175475, 0.408575426,
  4.85727749, 1.97743104, 6.96587918, -0.416234102, -1.03073655, 4.3804769,
  3.6759117, 3.44861921, -1.89314068, 5.6833749, 4.36958709, 11.8733539,
  -0.420537572, -0.027685633, -10.7973167, -1.14156064, 8.21933462, 3.35418049,
  6.37202301, -3.65495137, 1.1429003, -3.42236471, 1.68718848, -6.7382309,
  3.68850649, 6.18858145, 8.14322376, 3.63680709, -3.74664328, -3.72963644,
  3.44856442, -1.58495346, -0.559072792, -6.12981496, 6.78739719, -9.5631104,
  -2.5750002, -1.04995488, -7.21525409, 1.62943786, -1.23981917, 10.1346394,
  -0.48270453, -4.31042762, 4.00757822, 3.24152752, 5.22629306, 10.0712299,
  5.87095931, 1.04647177, 5.45936525, -3.19657561, -3.81060498, 8.12114308,
  -5.89753967, 5.49618602, -6.91001546, 4.11464529, 6.79523286, -2.19694991,
  4.976663, -6.09625623, -5.35445059, -0.338989324, -2.84321845, -2.68144509,
  6.55647339, -3.31971876, -1.31205627, 1.5093553, -1.5353567, -7.09611084,
  0.159135484, -10.37567, 3.52508415, 4.09312893, -10.3548444, 2.03129349,
  -6.34510794, -5.34743193, 2.7470228, 0.306097573, 2.5494922, 8.58333912,
  2.11429609, 2.16392886, -3.86375985, -9.771504, -5.62260587, 4.30017487,
  -2.85291795, -4.4972878, -1.28962144, -0.680245714, 2.35734682, -4.08670771,
  -7.30594997, 8.28267374, 2.79677008, 4.6435963, 1.13389407, -5.26020942,
  5.88670396, 3.4168165, -1.16521189, 7.74634961, -4.39999497, -0.636332662,
  2.22215644, 0.671126496, -8.05359797, -6.19092246, 1.02605963, -4.02991055,
  -10.7684287, 8.90123197, -2.66644477, -6.44111922, 4.63536721, -4.62291604,
  3.31851462, -6.45588289, 5.82539974, -2.58577972, 7.22076673, 3.638354,
  -4.73768232, 1.98782001, -10.4818527, -1.94923405, 7.47044667, 2.5816255,
  -2.69015656, -0.0670704553, 3.40176867, 2.52600519, -8.04354517, 7.95352648,
  2.23138083, 5.9069413, -8.70326415, -8.14757765, 9.73088696, 1.44788569,
  -1.2606108, 0.784916665, -4.30651308, -2.16802817, -7.40530614, 0.436812939,
  -0.405010089, -1.02838866, -1.02896429, 7.14925063, -0.222782808, 1.03409374,
  -3.19612559, 1.97869213, -1.05112294, -0.908827261, -4.73408232, -0.634616177,
  2.91808291, -3.30325921, 11.4777825, 3.28210517, 1.29597419, -11.3453703,
  -2.77968097, -2.9103374, -2.92684358, -3.56266404, 7.06281192, 4.56608526,
  -6.06664506, -3.43681914, -3.28974749, 10.5206531, -5.04405411, -0.946214557,
  3.44584602, 4.9870247, -2.95773556, 10.2650674, -2.82068857, -1.42300214
};
static const double gidsym_x_gravity[3] = {
  0.0, 0.0, -9.81
};
static const double gidsym_x_mass[15] = {
  0.9, 3.6, 9.225, 0.9, 3.6, 9.225,
  0.45, 1.275, 1.8, 0.45, 1.275, 1.8,
  5.025, 24.975, 10.65
};
static const double gidsym_x_com[45] = {
  0.07028000000000001, -0.02786, 0.00476, -0.020640000000000002, -0.17629999999999998, 0.00301,
  -0.01722, -0.18017999999999998, 0.013859999999999999, 0.07028000000000001, -0.02786, -0.00476,
  -0.020640000000000002, -0.17629999999999998, -0.00301, -0.01722, -0.18017999999999998, -0.013859999999999999,
  0.006559999999999999, -0.06712000000000001, 0.005920000000000001, 0.0026, -0.10842, 0.00364,
  0.0051, -0.1356, -0.0078000000000000005, 0.006559999999999999, -0.06712000000000001, -0.005920000000000001,
  0.0026, -0.10842, -0.00364, 0.0051, -0.1356, 0.0078000000000000005,
  -0.014879999999999999, 0.1332, 0.00024, -0.01728, 0.2784, -0.00096,
  0.0027999999999999995, -0.028000000000000004, -0.0006
};
static const double gidsym_x_inertia[90] = {
  0.0008537760000000002, 0.004235364000000001, 0.0040642560000000005, 0.0005097960000000001, -0.00021344400000000005, 0.0,
  0.052186175999999994, 0.0066564, 0.052186175999999994, -0.001065024, -0.000266256, 0.0016641,
  0.13685508899999999, 0.036614024999999994, 0.14645609999999998, 0.007973720999999998, -0.0006509159999999999, -0.007973720999999998,
  0.0008537760000000002, 0.004235364000000001, 0.0040642560000000005, 0.0005097960000000001, 0.00021344400000000005, -0.0,
  0.052186175999999994, 0.0066564, 0.052186175999999994, -0.001065024, 0.000266256, -0.0016641,
  0.13685508899999999, 0.036614024999999994, 0.14645609999999998, 0.007973720999999998, 0.0006509159999999999, 0.007973720999999998,
  0.0010716480000000001, 0.0004158720000000001, 0.0009031680000000001, 0.000139392, 6.48e-05, -0.00011520000000000001,
  0.006757296, 0.001042899, 0.006283251, 7.757099999999999e-05, 3.4476e-05, -0.000551616,
  0.0155682, 0.0031752, 0.0165888, 0.0005832000000000001, 0.00040500000000000003, 6.48e-05,
  0.0010716480000000001, 0.0004158720000000001, 0.0009031680000000001, 0.000139392, -6.48e-05, 0.00011520000000000001,
  0.006757296, 0.001042899, 0.006283251, 7.757099999999999e-05, -3.4476e-05, 0.000551616,
  0.0155682, 0.0031752, 0.0165888, 0.0005832000000000001, -0.00040500000000000003, -6.48e-05,
  0.027815184000000003, 0.018090000000000002, 0.031520016000000005, -0.002344464, -0.00011577600000000001, 0.00026049600000000003,
  0.41948409600000003, 0.35964, 0.45113241600000004, 0.18643737600000002, 0.002301696, -0.009206784,
  0.10864065000000003, 0.11966340000000003, 0.09611625000000003, -0.006656250000000002, -0.0015336000000000004, -0.0006816000000000002
};
static const double gidsym_x_cop_plate_r[12] = {
  0.203437724, -0.460139114, -0.14624317, -0.00240427701, -0.447243931, 0.0925468919,
  -0.480945646, -0.272427786, -0.0171994541, -0.157561366, -0.213729198, 0.240850476
};
static const double gidsym_x_grf_plate_r[12] = {
  6.1161991, -19.1844469, 744.510953, 54.6206767, 70.6790805, 659.754007,
  -5.86428268, 11.4935129, 779.032128, -22.3441827, -16.0143944, 726.462055
};
static const double gidsym_x_grm_plate_r[12] = {
  -1.79880003, 0.568124586, -2.77094098, 0.822065087, 4.40704706, -4.26684413,
  -2.87505509, 0.792825809, -2.80225642, 4.82277943, 3.94590269, 1.11839723
};
static const double gidsym_x_cop_plate_l[12] = {
  0.240342271, -0.29867489, -0.499304907, 0.000161275332, 0.421689108, 0.313924733,
  0.267314073, 0.46939326, -0.397391026, 0.202307833, 0.143815318, 0.365266906
};
static const double gidsym_x_grf_plate_l[12] = {
  -98.3631327, -99.6971977, 751.43997, 99.7421261, -70.5297382, 683.570863,
  69.1507134, 85.7703048, 614.446908, -30.7273853, 60.7752678, 711.320942
};
static const double gidsym_x_grm_plate_l[12] = {
  0.789853318, 0.499241415, 0.318825287, 4.54186441, -4.74105245, 0.0343412197,
  0.796453115, -4.65952138, 3.60291336, 2.37802675, -4.43346714, 1.66492862
};

/* Working copies of the inputs (perturbed by the checks), by full_body's slot index; the
 * slots' sizes and whether they are per frame. */
static double* gidsym_in[full_body_N_IN];
static const casadi_int gidsym_size[full_body_N_IN] = {
  full_body_SIZE_IN_p,
  full_body_SIZE_IN_pddot,
  full_body_SIZE_IN_q,
  full_body_SIZE_IN_qdot,
  full_body_SIZE_IN_qddot,
  full_body_SIZE_IN_gravity,
  full_body_SIZE_IN_mass,
  full_body_SIZE_IN_com,
  full_body_SIZE_IN_inertia,
  full_body_SIZE_IN_cop_plate_r,
  full_body_SIZE_IN_grf_plate_r,
  full_body_SIZE_IN_grm_plate_r,
  full_body_SIZE_IN_cop_plate_l,
  full_body_SIZE_IN_grf_plate_l,
  full_body_SIZE_IN_grm_plate_l
};
static const int gidsym_per_frame[full_body_N_IN] = {
  full_body_PER_FRAME_IN_p,
  full_body_PER_FRAME_IN_pddot,
  full_body_PER_FRAME_IN_q,
  full_body_PER_FRAME_IN_qdot,
  full_body_PER_FRAME_IN_qddot,
  full_body_PER_FRAME_IN_gravity,
  full_body_PER_FRAME_IN_mass,
  full_body_PER_FRAME_IN_com,
  full_body_PER_FRAME_IN_inertia,
  full_body_PER_FRAME_IN_cop_plate_r,
  full_body_PER_FRAME_IN_grf_plate_r,
  full_body_PER_FRAME_IN_grm_plate_r,
  full_body_PER_FRAME_IN_cop_plate_l,
  full_body_PER_FRAME_IN_grf_plate_l,
  full_body_PER_FRAME_IN_grm_plate_l
};

static double gidsym_max(double a, double b) { return a > b ? a : b; }

/* The wrench rows W (6n) of frame t: segment by segment, F x y z then M x y z. */
static int gidsym_wrench(casadi_int t, double* W, double* F, double* M, casadi_int* iw, double* w) {
  const double* in[full_body_N_IN];
  double* out[full_body_N_OUT];
  int i, a;
  for (i = 0; i < full_body_N_IN; ++i) in[i] = gidsym_in[i];
  out[full_body_OUT_F] = F;
  out[full_body_OUT_M] = M;
  if (full_body_batch(t, t + 1, in, out, iw, w)) return 1;
  for (i = 0; i < 15; ++i)
    for (a = 0; a < 3; ++a) {
      W[6 * i + a] = F[t * 45 + 3 * i + a];
      W[6 * i + 3 + a] = M[t * 45 + 3 * i + a];
    }
  return 0;
}

/* Frame t of an output (nrow x ncol, pattern colind/row) as a dense column-major block. */
static void gidsym_frame_dense(const double* out, casadi_int t, const casadi_int* colind, const casadi_int* row,
    casadi_int nrow, casadi_int ncol, double* d) {
  casadi_int c, k;
  (void)colind;
  (void)row;
  for (k = 0; k < nrow * ncol; ++k) d[k] = out[t * nrow * ncol + k];
  (void)c;
}

/* full_body_jacobian_bsp: column j is entry gidsym_full_body_jacobian_bsp_entry[j] of full_body's input gidsym_full_body_jacobian_bsp_slot[j]. */
static const int gidsym_full_body_jacobian_bsp_slot[150] = {
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_mass, full_body_IN_com,
  full_body_IN_com, full_body_IN_com, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_mass, full_body_IN_com, full_body_IN_com, full_body_IN_com,
  full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia, full_body_IN_inertia,
  full_body_IN_inertia, full_body_IN_inertia
};
static const int gidsym_full_body_jacobian_bsp_entry[150] = {
  0, 0, 1, 2, 0, 1, 2, 3, 4, 5, 1, 3, 4, 5, 6, 7,
  8, 9, 10, 11, 2, 6, 7, 8, 12, 13, 14, 15, 16, 17, 3, 9,
  10, 11, 18, 19, 20, 21, 22, 23, 4, 12, 13, 14, 24, 25, 26, 27,
  28, 29, 5, 15, 16, 17, 30, 31, 32, 33, 34, 35, 6, 18, 19, 20,
  36, 37, 38, 39, 40, 41, 7, 21, 22, 23, 42, 43, 44, 45, 46, 47,
  8, 24, 25, 26, 48, 49, 50, 51, 52, 53, 9, 27, 28, 29, 54, 55,
  56, 57, 58, 59, 10, 30, 31, 32, 60, 61, 62, 63, 64, 65, 11, 33,
  34, 35, 66, 67, 68, 69, 70, 71, 12, 36, 37, 38, 72, 73, 74, 75,
  76, 77, 13, 39, 40, 41, 78, 79, 80, 81, 82, 83, 14, 42, 43, 44,
  84, 85, 86, 87, 88, 89
};
static const char* const gidsym_full_body_jacobian_bsp_columns[150] = {
  "r_foot.mass", "r_foot.com.x", "r_foot.com.y", "r_foot.com.z",
  "r_foot.inertia.xx", "r_foot.inertia.yy", "r_foot.inertia.zz", "r_foot.inertia.xy",
  "r_foot.inertia.xz", "r_foot.inertia.yz", "r_shank.mass", "r_shank.com.x",
  "r_shank.com.y", "r_shank.com.z", "r_shank.inertia.xx", "r_shank.inertia.yy",
  "r_shank.inertia.zz", "r_shank.inertia.xy", "r_shank.inertia.xz", "r_shank.inertia.yz",
  "r_thigh.mass", "r_thigh.com.x", "r_thigh.com.y", "r_thigh.com.z",
  "r_thigh.inertia.xx", "r_thigh.inertia.yy", "r_thigh.inertia.zz", "r_thigh.inertia.xy",
  "r_thigh.inertia.xz", "r_thigh.inertia.yz", "l_foot.mass", "l_foot.com.x",
  "l_foot.com.y", "l_foot.com.z", "l_foot.inertia.xx", "l_foot.inertia.yy",
  "l_foot.inertia.zz", "l_foot.inertia.xy", "l_foot.inertia.xz", "l_foot.inertia.yz",
  "l_shank.mass", "l_shank.com.x", "l_shank.com.y", "l_shank.com.z",
  "l_shank.inertia.xx", "l_shank.inertia.yy", "l_shank.inertia.zz", "l_shank.inertia.xy",
  "l_shank.inertia.xz", "l_shank.inertia.yz", "l_thigh.mass", "l_thigh.com.x",
  "l_thigh.com.y", "l_thigh.com.z", "l_thigh.inertia.xx", "l_thigh.inertia.yy",
  "l_thigh.inertia.zz", "l_thigh.inertia.xy", "l_thigh.inertia.xz", "l_thigh.inertia.yz",
  "r_hand.mass", "r_hand.com.x", "r_hand.com.y", "r_hand.com.z",
  "r_hand.inertia.xx", "r_hand.inertia.yy", "r_hand.inertia.zz", "r_hand.inertia.xy",
  "r_hand.inertia.xz", "r_hand.inertia.yz", "r_forearm.mass", "r_forearm.com.x",
  "r_forearm.com.y", "r_forearm.com.z", "r_forearm.inertia.xx", "r_forearm.inertia.yy",
  "r_forearm.inertia.zz", "r_forearm.inertia.xy", "r_forearm.inertia.xz", "r_forearm.inertia.yz",
  "r_arm.mass", "r_arm.com.x", "r_arm.com.y", "r_arm.com.z",
  "r_arm.inertia.xx", "r_arm.inertia.yy", "r_arm.inertia.zz", "r_arm.inertia.xy",
  "r_arm.inertia.xz", "r_arm.inertia.yz", "l_hand.mass", "l_hand.com.x",
  "l_hand.com.y", "l_hand.com.z", "l_hand.inertia.xx", "l_hand.inertia.yy",
  "l_hand.inertia.zz", "l_hand.inertia.xy", "l_hand.inertia.xz", "l_hand.inertia.yz",
  "l_forearm.mass", "l_forearm.com.x", "l_forearm.com.y", "l_forearm.com.z",
  "l_forearm.inertia.xx", "l_forearm.inertia.yy", "l_forearm.inertia.zz", "l_forearm.inertia.xy",
  "l_forearm.inertia.xz", "l_forearm.inertia.yz", "l_arm.mass", "l_arm.com.x",
  "l_arm.com.y", "l_arm.com.z", "l_arm.inertia.xx", "l_arm.inertia.yy",
  "l_arm.inertia.zz", "l_arm.inertia.xy", "l_arm.inertia.xz", "l_arm.inertia.yz",
  "head.mass", "head.com.x", "head.com.y", "head.com.z",
  "head.inertia.xx", "head.inertia.yy", "head.inertia.zz", "head.inertia.xy",
  "head.inertia.xz", "head.inertia.yz", "torso.mass", "torso.com.x",
  "torso.com.y", "torso.com.z", "torso.inertia.xx", "torso.inertia.yy",
  "torso.inertia.zz", "torso.inertia.xy", "torso.inertia.xz", "torso.inertia.yz",
  "pelvis.mass", "pelvis.com.x", "pelvis.com.y", "pelvis.com.z",
  "pelvis.inertia.xx", "pelvis.inertia.yy", "pelvis.inertia.zz", "pelvis.inertia.xy",
  "pelvis.inertia.xz", "pelvis.inertia.yz"
};

static int gidsym_check_full_body_jacobian_bsp(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[full_body_jacobian_bsp_N_IN];
  double* out[1];
  double *J, *Jt, Wp[GIDSYM_ROWS], Wm[GIDSYM_ROWS], W[GIDSYM_ROWS];
  double err = 0, scale = 1;
  casadi_int t;
  int j, r, worst_j = 0, worst_r = 0, ok;
  J = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * full_body_jacobian_bsp_SIZE_OUT_J));
  Jt = (double*)malloc(sizeof(double) * 13500);
  if (!J || !Jt) {
    free(J);
    free(Jt);
    printf("%s: out of memory\n", "full_body_jacobian_bsp");
    return 1;
  }
  in[full_body_jacobian_bsp_IN_p] = gidsym_in[full_body_IN_p];
  in[full_body_jacobian_bsp_IN_pddot] = gidsym_in[full_body_IN_pddot];
  in[full_body_jacobian_bsp_IN_q] = gidsym_in[full_body_IN_q];
  in[full_body_jacobian_bsp_IN_qdot] = gidsym_in[full_body_IN_qdot];
  in[full_body_jacobian_bsp_IN_qddot] = gidsym_in[full_body_IN_qddot];
  in[full_body_jacobian_bsp_IN_gravity] = gidsym_in[full_body_IN_gravity];
  in[full_body_jacobian_bsp_IN_mass] = gidsym_in[full_body_IN_mass];
  in[full_body_jacobian_bsp_IN_com] = gidsym_in[full_body_IN_com];
  in[full_body_jacobian_bsp_IN_inertia] = gidsym_in[full_body_IN_inertia];
  in[full_body_jacobian_bsp_IN_cop_plate_r] = gidsym_in[full_body_IN_cop_plate_r];
  in[full_body_jacobian_bsp_IN_grf_plate_r] = gidsym_in[full_body_IN_grf_plate_r];
  in[full_body_jacobian_bsp_IN_grm_plate_r] = gidsym_in[full_body_IN_grm_plate_r];
  in[full_body_jacobian_bsp_IN_cop_plate_l] = gidsym_in[full_body_IN_cop_plate_l];
  in[full_body_jacobian_bsp_IN_grf_plate_l] = gidsym_in[full_body_IN_grf_plate_l];
  in[full_body_jacobian_bsp_IN_grm_plate_l] = gidsym_in[full_body_IN_grm_plate_l];
  out[full_body_jacobian_bsp_OUT_J] = J;
  if (full_body_jacobian_bsp_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("full_body_jacobian_bsp: the batch driver failed\n");
    free(J);
    free(Jt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(J, t, full_body_jacobian_bsp_J_colind, full_body_jacobian_bsp_J_row, GIDSYM_ROWS, 150, Jt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) scale = gidsym_max(scale, fabs(W[r]));
    for (j = 0; j < 150; ++j) {
      int s = gidsym_full_body_jacobian_bsp_slot[j];
      double* x = gidsym_in[s] + (gidsym_per_frame[s] ? t * gidsym_size[s] : 0) + gidsym_full_body_jacobian_bsp_entry[j];
      double x0 = *x, h = GIDSYM_FD_STEP * gidsym_max(1.0, fabs(x0));
      *x = x0 + h;
      if (gidsym_wrench(t, Wp, F, M, iw, w)) return 1;
      *x = x0 - h;
      if (gidsym_wrench(t, Wm, F, M, iw, w)) return 1;
      *x = x0;
      for (r = 0; r < GIDSYM_ROWS; ++r) {
        double fd = (Wp[r] - Wm[r]) / (2 * h), e = fabs(fd - Jt[j * GIDSYM_ROWS + r]);
        scale = gidsym_max(scale, fabs(Jt[j * GIDSYM_ROWS + r]));
        if (!(e <= err)) {
          err = e;
          worst_j = j;
          worst_r = r;
        }
      }
    }
  }
  ok = err <= GIDSYM_FD_TOL * scale;
  printf("%s: max |J - central difference| = %.3g at row %d, column %s (tolerance %.3g): %s\n", "full_body_jacobian_bsp", err,
         worst_r, gidsym_full_body_jacobian_bsp_columns[worst_j], GIDSYM_FD_TOL * scale, ok ? "ok" : "FAILED");
  free(J);
  free(Jt);
  return !ok;
}

/* full_body_jacobian_kinematics: column j is entry gidsym_full_body_jacobian_kinematics_entry[j] of full_body's input gidsym_full_body_jacobian_kinematics_slot[j]. */
static const int gidsym_full_body_jacobian_kinematics_slot[270] = {
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_p, full_body_IN_p,
  full_body_IN_p, full_body_IN_pddot, full_body_IN_pddot, full_body_IN_pddot,
  full_body_IN_q, full_body_IN_q, full_body_IN_q, full_body_IN_q,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_p, full_body_IN_p, full_body_IN_p, full_body_IN_pddot,
  full_body_IN_pddot, full_body_IN_pddot, full_body_IN_q, full_body_IN_q,
  full_body_IN_q, full_body_IN_q, full_body_IN_qdot, full_body_IN_qdot,
  full_body_IN_qdot, full_body_IN_qdot, full_body_IN_qddot, full_body_IN_qddot,
  full_body_IN_qddot, full_body_IN_qddot
};
static const int gidsym_full_body_jacobian_kinematics_entry[270] = {
  0, 1, 2, 0, 1, 2, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1,
  2, 3, 3, 4, 5, 3, 4, 5, 4, 5, 6, 7, 4, 5, 6, 7,
  4, 5, 6, 7, 6, 7, 8, 6, 7, 8, 8, 9, 10, 11, 8, 9,
  10, 11, 8, 9, 10, 11, 9, 10, 11, 9, 10, 11, 12, 13, 14, 15,
  12, 13, 14, 15, 12, 13, 14, 15, 12, 13, 14, 12, 13, 14, 16, 17,
  18, 19, 16, 17, 18, 19, 16, 17, 18, 19, 15, 16, 17, 15, 16, 17,
  20, 21, 22, 23, 20, 21, 22, 23, 20, 21, 22, 23, 18, 19, 20, 18,
  19, 20, 24, 25, 26, 27, 24, 25, 26, 27, 24, 25, 26, 27, 21, 22,
  23, 21, 22, 23, 28, 29, 30, 31, 28, 29, 30, 31, 28, 29, 30, 31,
  24, 25, 26, 24, 25, 26, 32, 33, 34, 35, 32, 33, 34, 35, 32, 33,
  34, 35, 27, 28, 29, 27, 28, 29, 36, 37, 38, 39, 36, 37, 38, 39,
  36, 37, 38, 39, 30, 31, 32, 30, 31, 32, 40, 41, 42, 43, 40, 41,
  42, 43, 40, 41, 42, 43, 33, 34, 35, 33, 34, 35, 44, 45, 46, 47,
  44, 45, 46, 47, 44, 45, 46, 47, 36, 37, 38, 36, 37, 38, 48, 49,
  50, 51, 48, 49, 50, 51, 48, 49, 50, 51, 39, 40, 41, 39, 40, 41,
  52, 53, 54, 55, 52, 53, 54, 55, 52, 53, 54, 55, 42, 43, 44, 42,
  43, 44, 56, 57, 58, 59, 56, 57, 58, 59, 56, 57, 58, 59
};
static const char* const gidsym_full_body_jacobian_kinematics_columns[270] = {
  "r_foot.p.x", "r_foot.p.y", "r_foot.p.z", "r_foot.pddot.x",
  "r_foot.pddot.y", "r_foot.pddot.z", "r_foot.q.s", "r_foot.q.x",
  "r_foot.q.y", "r_foot.q.z", "r_foot.qdot.s", "r_foot.qdot.x",
  "r_foot.qdot.y", "r_foot.qdot.z", "r_foot.qddot.s", "r_foot.qddot.x",
  "r_foot.qddot.y", "r_foot.qddot.z", "r_shank.p.x", "r_shank.p.y",
  "r_shank.p.z", "r_shank.pddot.x", "r_shank.pddot.y", "r_shank.pddot.z",
  "r_shank.q.s", "r_shank.q.x", "r_shank.q.y", "r_shank.q.z",
  "r_shank.qdot.s", "r_shank.qdot.x", "r_shank.qdot.y", "r_shank.qdot.z",
  "r_shank.qddot.s", "r_shank.qddot.x", "r_shank.qddot.y", "r_shank.qddot.z",
  "r_thigh.p.x", "r_thigh.p.y", "r_thigh.p.z", "r_thigh.pddot.x",
  "r_thigh.pddot.y", "r_thigh.pddot.z", "r_thigh.q.s", "r_thigh.q.x",
  "r_thigh.q.y", "r_thigh.q.z", "r_thigh.qdot.s", "r_thigh.qdot.x",
  "r_thigh.qdot.y", "r_thigh.qdot.z", "r_thigh.qddot.s", "r_thigh.qddot.x",
  "r_thigh.qddot.y", "r_thigh.qddot.z", "l_foot.p.x", "l_foot.p.y",
  "l_foot.p.z", "l_foot.pddot.x", "l_foot.pddot.y", "l_foot.pddot.z",
  "l_foot.q.s", "l_foot.q.x", "l_foot.q.y", "l_foot.q.z",
  "l_foot.qdot.s", "l_foot.qdot.x", "l_foot.qdot.y", "l_foot.qdot.z",
  "l_foot.qddot.s", "l_foot.qddot.x", "l_foot.qddot.y", "l_foot.qddot.z",
  "l_shank.p.x", "l_shank.p.y", "l_shank.p.z", "l_shank.pddot.x",
  "l_shank.pddot.y", "l_shank.pddot.z", "l_shank.q.s", "l_shank.q.x",
  "l_shank.q.y", "l_shank.q.z", "l_shank.qdot.s", "l_shank.qdot.x",
  "l_shank.qdot.y", "l_shank.qdot.z", "l_shank.qddot.s", "l_shank.qddot.x",
  "l_shank.qddot.y", "l_shank.qddot.z", "l_thigh.p.x", "l_thigh.p.y",
  "l_thigh.p.z", "l_thigh.pddot.x", "l_thigh.pddot.y", "l_thigh.pddot.z",
  "l_thigh.q.s", "l_thigh.q.x", "l_thigh.q.y", "l_thigh.q.z",
  "l_thigh.qdot.s", "l_thigh.qdot.x", "l_thigh.qdot.y", "l_thigh.qdot.z",
  "l_thigh.qddot.s", "l_thigh.qddot.x", "l_thigh.qddot.y", "l_thigh.qddot.z",
  "r_hand.p.x", "r_hand.p.y", "r_hand.p.z", "r_hand.pddot.x",
  "r_hand.pddot.y", "r_hand.pddot.z", "r_hand.q.s", "r_hand.q.x",
  "r_hand.q.y", "r_hand.q.z", "r_hand.qdot.s", "r_hand.qdot.x",
  "r_hand.qdot.y", "r_hand.qdot.z", "r_hand.qddot.s", "r_hand.qddot.x",
  "r_hand.qddot.y", "r_hand.qddot.z", "r_forearm.p.x", "r_forearm.p.y",
  "r_forearm.p.z", "r_forearm.pddot.x", "r_forearm.pddot.y", "r_forearm.pddot.z",
  "r_forearm.q.s", "r_forearm.q.x", "r_forearm.q.y", "r_forearm.q.z",
  "r_forearm.qdot.s", "r_forearm.qdot.x", "r_forearm.qdot.y", "r_forearm.qdot.z",
  "r_forearm.qddot.s", "r_forearm.qddot.x", "r_forearm.qddot.y", "r_forearm.qddot.z",
  "r_arm.p.x", "r_arm.p.y", "r_arm.p.z", "r_arm.pddot.x",
  "r_arm.pddot.y", "r_arm.pddot.z", "r_arm.q.s", "r_arm.q.x",
  "r_arm.q.y", "r_arm.q.z", "r_arm.qdot.s", "r_arm.qdot.x",
  "r_arm.qdot.y", "r_arm.qdot.z", "r_arm.qddot.s", "r_arm.qddot.x",
  "r_arm.qddot.y", "r_arm.qddot.z", "l_hand.p.x", "l_hand.p.y",
  "l_hand.p.z", "l_hand.pddot.x", "l_hand.pddot.y", "l_hand.pddot.z",
  "l_hand.q.s", "l_hand.q.x", "l_hand.q.y", "l_hand.q.z",
  "l_hand.qdot.s", "l_hand.qdot.x", "l_hand.qdot.y", "l_hand.qdot.z",
  "l_hand.qddot.s", "l_hand.qddot.x", "l_hand.qddot.y", "l_hand.qddot.z",
  "l_forearm.p.x", "l_forearm.p.y", "l_forearm.p.z", "l_forearm.pddot.x",
  "l_forearm.pddot.y", "l_forearm.pddot.z", "l_forearm.q.s", "l_forearm.q.x",
  "l_forearm.q.y", "l_forearm.q.z", "l_forearm.qdot.s", "l_forearm.qdot.x",
  "l_forearm.qdot.y", "l_forearm.qdot.z", "l_forearm.qddot.s", "l_forearm.qddot.x",
  "l_forearm.qddot.y", "l_forearm.qddot.z", "l_arm.p.x", "l_arm.p.y",
  "l_arm.p.z", "l_arm.pddot.x", "l_arm.pddot.y", "l_arm.pddot.z",
  "l_arm.q.s", "l_arm.q.x", "l_arm.q.y", "l_arm.q.z",
  "l_arm.qdot.s", "l_arm.qdot.x", "l_arm.qdot.y", "l_arm.qdot.z",
  "l_arm.qddot.s", "l_arm.qddot.x", "l_arm.qddot.y", "l_arm.qddot.z",
  "head.p.x", "head.p.y", "head.p.z", "head.pddot.x",
  "head.pddot.y", "head.pddot.z", "head.q.s", "head.q.x",
  "head.q.y", "head.q.z", "head.qdot.s", "head.qdot.x",
  "head.qdot.y", "head.qdot.z", "head.qddot.s", "head.qddot.x",
  "head.qddot.y", "head.qddot.z", "torso.p.x", "torso.p.y",
  "torso.p.z", "torso.pddot.x", "torso.pddot.y", "torso.pddot.z",
  "torso.q.s", "torso.q.x", "torso.q.y", "torso.q.z",
  "torso.qdot.s", "torso.qdot.x", "torso.qdot.y", "torso.qdot.z",
  "torso.qddot.s", "torso.qddot.x", "torso.qddot.y", "torso.qddot.z",
  "pelvis.p.x", "pelvis.p.y", "pelvis.p.z", "pelvis.pddot.x",
  "pelvis.pddot.y", "pelvis.pddot.z", "pelvis.q.s", "pelvis.q.x",
  "pelvis.q.y", "pelvis.q.z", "pelvis.qdot.s", "pelvis.qdot.x",
  "pelvis.qdot.y", "pelvis.qdot.z", "pelvis.qddot.s", "pelvis.qddot.x",
  "pelvis.qddot.y", "pelvis.qddot.z"
};

static int gidsym_check_full_body_jacobian_kinematics(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[full_body_jacobian_kinematics_N_IN];
  double* out[1];
  double *J, *Jt, Wp[GIDSYM_ROWS], Wm[GIDSYM_ROWS], W[GIDSYM_ROWS];
  double err = 0, scale = 1;
  casadi_int t;
  int j, r, worst_j = 0, worst_r = 0, ok;
  J = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * full_body_jacobian_kinematics_SIZE_OUT_J));
  Jt = (double*)malloc(sizeof(double) * 24300);
  if (!J || !Jt) {
    free(J);
    free(Jt);
    printf("%s: out of memory\n", "full_body_jacobian_kinematics");
    return 1;
  }
  in[full_body_jacobian_kinematics_IN_p] = gidsym_in[full_body_IN_p];
  in[full_body_jacobian_kinematics_IN_pddot] = gidsym_in[full_body_IN_pddot];
  in[full_body_jacobian_kinematics_IN_q] = gidsym_in[full_body_IN_q];
  in[full_body_jacobian_kinematics_IN_qdot] = gidsym_in[full_body_IN_qdot];
  in[full_body_jacobian_kinematics_IN_qddot] = gidsym_in[full_body_IN_qddot];
  in[full_body_jacobian_kinematics_IN_gravity] = gidsym_in[full_body_IN_gravity];
  in[full_body_jacobian_kinematics_IN_mass] = gidsym_in[full_body_IN_mass];
  in[full_body_jacobian_kinematics_IN_com] = gidsym_in[full_body_IN_com];
  in[full_body_jacobian_kinematics_IN_inertia] = gidsym_in[full_body_IN_inertia];
  in[full_body_jacobian_kinematics_IN_cop_plate_r] = gidsym_in[full_body_IN_cop_plate_r];
  in[full_body_jacobian_kinematics_IN_grf_plate_r] = gidsym_in[full_body_IN_grf_plate_r];
  in[full_body_jacobian_kinematics_IN_grm_plate_r] = gidsym_in[full_body_IN_grm_plate_r];
  in[full_body_jacobian_kinematics_IN_cop_plate_l] = gidsym_in[full_body_IN_cop_plate_l];
  in[full_body_jacobian_kinematics_IN_grf_plate_l] = gidsym_in[full_body_IN_grf_plate_l];
  in[full_body_jacobian_kinematics_IN_grm_plate_l] = gidsym_in[full_body_IN_grm_plate_l];
  out[full_body_jacobian_kinematics_OUT_J] = J;
  if (full_body_jacobian_kinematics_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("full_body_jacobian_kinematics: the batch driver failed\n");
    free(J);
    free(Jt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(J, t, full_body_jacobian_kinematics_J_colind, full_body_jacobian_kinematics_J_row, GIDSYM_ROWS, 270, Jt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) scale = gidsym_max(scale, fabs(W[r]));
    for (j = 0; j < 270; ++j) {
      int s = gidsym_full_body_jacobian_kinematics_slot[j];
      double* x = gidsym_in[s] + (gidsym_per_frame[s] ? t * gidsym_size[s] : 0) + gidsym_full_body_jacobian_kinematics_entry[j];
      double x0 = *x, h = GIDSYM_FD_STEP * gidsym_max(1.0, fabs(x0));
      *x = x0 + h;
      if (gidsym_wrench(t, Wp, F, M, iw, w)) return 1;
      *x = x0 - h;
      if (gidsym_wrench(t, Wm, F, M, iw, w)) return 1;
      *x = x0;
      for (r = 0; r < GIDSYM_ROWS; ++r) {
        double fd = (Wp[r] - Wm[r]) / (2 * h), e = fabs(fd - Jt[j * GIDSYM_ROWS + r]);
        scale = gidsym_max(scale, fabs(Jt[j * GIDSYM_ROWS + r]));
        if (!(e <= err)) {
          err = e;
          worst_j = j;
          worst_r = r;
        }
      }
    }
  }
  ok = err <= GIDSYM_FD_TOL * scale;
  printf("%s: max |J - central difference| = %.3g at row %d, column %s (tolerance %.3g): %s\n", "full_body_jacobian_kinematics", err,
         worst_r, gidsym_full_body_jacobian_kinematics_columns[worst_j], GIDSYM_FD_TOL * scale, ok ? "ok" : "FAILED");
  free(J);
  free(Jt);
  return !ok;
}

/* full_body_jacobian_loads: column j is entry gidsym_full_body_jacobian_loads_entry[j] of full_body's input gidsym_full_body_jacobian_loads_slot[j]. */
static const int gidsym_full_body_jacobian_loads_slot[18] = {
  full_body_IN_cop_plate_r, full_body_IN_cop_plate_r, full_body_IN_cop_plate_r, full_body_IN_grf_plate_r,
  full_body_IN_grf_plate_r, full_body_IN_grf_plate_r, full_body_IN_grm_plate_r, full_body_IN_grm_plate_r,
  full_body_IN_grm_plate_r, full_body_IN_cop_plate_l, full_body_IN_cop_plate_l, full_body_IN_cop_plate_l,
  full_body_IN_grf_plate_l, full_body_IN_grf_plate_l, full_body_IN_grf_plate_l, full_body_IN_grm_plate_l,
  full_body_IN_grm_plate_l, full_body_IN_grm_plate_l
};
static const int gidsym_full_body_jacobian_loads_entry[18] = {
  0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0,
  1, 2
};
static const char* const gidsym_full_body_jacobian_loads_columns[18] = {
  "plate_r.cop.x", "plate_r.cop.y", "plate_r.cop.z", "plate_r.grf.x",
  "plate_r.grf.y", "plate_r.grf.z", "plate_r.grm.x", "plate_r.grm.y",
  "plate_r.grm.z", "plate_l.cop.x", "plate_l.cop.y", "plate_l.cop.z",
  "plate_l.grf.x", "plate_l.grf.y", "plate_l.grf.z", "plate_l.grm.x",
  "plate_l.grm.y", "plate_l.grm.z"
};

static int gidsym_check_full_body_jacobian_loads(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[full_body_jacobian_loads_N_IN];
  double* out[1];
  double *J, *Jt, Wp[GIDSYM_ROWS], Wm[GIDSYM_ROWS], W[GIDSYM_ROWS];
  double err = 0, scale = 1;
  casadi_int t;
  int j, r, worst_j = 0, worst_r = 0, ok;
  J = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * full_body_jacobian_loads_SIZE_OUT_J));
  Jt = (double*)malloc(sizeof(double) * 1620);
  if (!J || !Jt) {
    free(J);
    free(Jt);
    printf("%s: out of memory\n", "full_body_jacobian_loads");
    return 1;
  }
  in[full_body_jacobian_loads_IN_p] = gidsym_in[full_body_IN_p];
  in[full_body_jacobian_loads_IN_pddot] = gidsym_in[full_body_IN_pddot];
  in[full_body_jacobian_loads_IN_q] = gidsym_in[full_body_IN_q];
  in[full_body_jacobian_loads_IN_qdot] = gidsym_in[full_body_IN_qdot];
  in[full_body_jacobian_loads_IN_qddot] = gidsym_in[full_body_IN_qddot];
  in[full_body_jacobian_loads_IN_gravity] = gidsym_in[full_body_IN_gravity];
  in[full_body_jacobian_loads_IN_mass] = gidsym_in[full_body_IN_mass];
  in[full_body_jacobian_loads_IN_com] = gidsym_in[full_body_IN_com];
  in[full_body_jacobian_loads_IN_inertia] = gidsym_in[full_body_IN_inertia];
  in[full_body_jacobian_loads_IN_cop_plate_r] = gidsym_in[full_body_IN_cop_plate_r];
  in[full_body_jacobian_loads_IN_grf_plate_r] = gidsym_in[full_body_IN_grf_plate_r];
  in[full_body_jacobian_loads_IN_grm_plate_r] = gidsym_in[full_body_IN_grm_plate_r];
  in[full_body_jacobian_loads_IN_cop_plate_l] = gidsym_in[full_body_IN_cop_plate_l];
  in[full_body_jacobian_loads_IN_grf_plate_l] = gidsym_in[full_body_IN_grf_plate_l];
  in[full_body_jacobian_loads_IN_grm_plate_l] = gidsym_in[full_body_IN_grm_plate_l];
  out[full_body_jacobian_loads_OUT_J] = J;
  if (full_body_jacobian_loads_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("full_body_jacobian_loads: the batch driver failed\n");
    free(J);
    free(Jt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(J, t, full_body_jacobian_loads_J_colind, full_body_jacobian_loads_J_row, GIDSYM_ROWS, 18, Jt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) scale = gidsym_max(scale, fabs(W[r]));
    for (j = 0; j < 18; ++j) {
      int s = gidsym_full_body_jacobian_loads_slot[j];
      double* x = gidsym_in[s] + (gidsym_per_frame[s] ? t * gidsym_size[s] : 0) + gidsym_full_body_jacobian_loads_entry[j];
      double x0 = *x, h = GIDSYM_FD_STEP * gidsym_max(1.0, fabs(x0));
      *x = x0 + h;
      if (gidsym_wrench(t, Wp, F, M, iw, w)) return 1;
      *x = x0 - h;
      if (gidsym_wrench(t, Wm, F, M, iw, w)) return 1;
      *x = x0;
      for (r = 0; r < GIDSYM_ROWS; ++r) {
        double fd = (Wp[r] - Wm[r]) / (2 * h), e = fabs(fd - Jt[j * GIDSYM_ROWS + r]);
        scale = gidsym_max(scale, fabs(Jt[j * GIDSYM_ROWS + r]));
        if (!(e <= err)) {
          err = e;
          worst_j = j;
          worst_r = r;
        }
      }
    }
  }
  ok = err <= GIDSYM_FD_TOL * scale;
  printf("%s: max |J - central difference| = %.3g at row %d, column %s (tolerance %.3g): %s\n", "full_body_jacobian_loads", err,
         worst_r, gidsym_full_body_jacobian_loads_columns[worst_j], GIDSYM_FD_TOL * scale, ok ? "ok" : "FAILED");
  free(J);
  free(Jt);
  return !ok;
}

/* pi of segment i from the BSPs: m, m c, I_P = I + m (|c|^2 E - c c^T) (xx yy zz xy xz yz). */
static void gidsym_pi(int i, double* pi) {
  const double m = gidsym_in[full_body_IN_mass][i];
  const double* c = gidsym_in[full_body_IN_com] + 3 * i;
  const double* I = gidsym_in[full_body_IN_inertia] + 6 * i;
  pi[0] = m;
  pi[1] = m * c[0];
  pi[2] = m * c[1];
  pi[3] = m * c[2];
  pi[4] = I[0] + m * (c[1] * c[1] + c[2] * c[2]);
  pi[5] = I[1] + m * (c[0] * c[0] + c[2] * c[2]);
  pi[6] = I[2] + m * (c[0] * c[0] + c[1] * c[1]);
  pi[7] = I[3] - m * c[0] * c[1];
  pi[8] = I[4] - m * c[0] * c[2];
  pi[9] = I[5] - m * c[1] * c[2];
}

static int gidsym_check_regressor(double* F, double* M, casadi_int* iw, double* w) {
  const double* in[full_body_regressor_N_IN];
  double* out[2];
  double *Y, *L, *Yt, Lt[GIDSYM_ROWS], W[GIDSYM_ROWS], pi[150];
  double err = 0, scale = 1;
  casadi_int t;
  int i, r, c, worst_r = 0, ok;
  Y = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * full_body_regressor_SIZE_OUT_Y));
  L = (double*)malloc(sizeof(double) * (size_t)(GIDSYM_T * full_body_regressor_SIZE_OUT_W_loads));
  Yt = (double*)malloc(sizeof(double) * 13500);
  if (!Y || !L || !Yt) {
    free(Y);
    free(L);
    free(Yt);
    printf("full_body_regressor: out of memory\n");
    return 1;
  }
  in[full_body_regressor_IN_p] = gidsym_in[full_body_IN_p];
  in[full_body_regressor_IN_pddot] = gidsym_in[full_body_IN_pddot];
  in[full_body_regressor_IN_q] = gidsym_in[full_body_IN_q];
  in[full_body_regressor_IN_qdot] = gidsym_in[full_body_IN_qdot];
  in[full_body_regressor_IN_qddot] = gidsym_in[full_body_IN_qddot];
  in[full_body_regressor_IN_gravity] = gidsym_in[full_body_IN_gravity];
  in[full_body_regressor_IN_cop_plate_r] = gidsym_in[full_body_IN_cop_plate_r];
  in[full_body_regressor_IN_grf_plate_r] = gidsym_in[full_body_IN_grf_plate_r];
  in[full_body_regressor_IN_grm_plate_r] = gidsym_in[full_body_IN_grm_plate_r];
  in[full_body_regressor_IN_cop_plate_l] = gidsym_in[full_body_IN_cop_plate_l];
  in[full_body_regressor_IN_grf_plate_l] = gidsym_in[full_body_IN_grf_plate_l];
  in[full_body_regressor_IN_grm_plate_l] = gidsym_in[full_body_IN_grm_plate_l];
  out[full_body_regressor_OUT_Y] = Y;
  out[full_body_regressor_OUT_W_loads] = L;
  for (i = 0; i < 15; ++i) gidsym_pi(i, pi + 10 * i);
  if (full_body_regressor_batch(0, GIDSYM_T, in, out, iw, w)) {
    printf("full_body_regressor: the batch driver failed\n");
    free(Y);
    free(L);
    free(Yt);
    return 1;
  }
  for (t = 0; t < GIDSYM_T; ++t) {
    gidsym_frame_dense(Y, t, full_body_regressor_Y_colind, full_body_regressor_Y_row, GIDSYM_ROWS, 150, Yt);
    gidsym_frame_dense(L, t, full_body_regressor_W_loads_colind, full_body_regressor_W_loads_row, GIDSYM_ROWS, 1, Lt);
    if (gidsym_wrench(t, W, F, M, iw, w)) return 1;
    for (r = 0; r < GIDSYM_ROWS; ++r) {
      double v = Lt[r], e;
      for (c = 0; c < 150; ++c) v += Yt[c * GIDSYM_ROWS + r] * pi[c];
      e = fabs(v - W[r]);
      scale = gidsym_max(scale, fabs(W[r]));
      if (!(e <= err)) {
        err = e;
        worst_r = r;
      }
    }
  }
  ok = err <= GIDSYM_PI_TOL * scale;
  printf("%s: max |Y pi + W_loads - W| = %.3g at row %d (tolerance %.3g): %s\n", "full_body_regressor", err,
         worst_r, GIDSYM_PI_TOL * scale, ok ? "ok" : "FAILED");
  free(Y);
  free(L);
  free(Yt);
  return !ok;
}

int main(void) {
  casadi_int sz_iw = 0, sz_w = 0, a, b;
  casadi_int* iw = 0;
  double *w = 0, *F = 0, *M = 0;
  int i, failures = 0;
  casadi_int t;
  full_body_batch_work(&a, &b);
  sz_iw = a;
  sz_w = b;
  full_body_scs_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  full_body_jacobian_bsp_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  full_body_jacobian_kinematics_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  full_body_jacobian_loads_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  full_body_regressor_batch_work(&a, &b);
  sz_iw = a > sz_iw ? a : sz_iw;
  sz_w = b > sz_w ? b : sz_w;
  iw = (casadi_int*)malloc(sizeof(casadi_int) * (size_t)(sz_iw > 0 ? sz_iw : 1));
  w = (double*)malloc(sizeof(double) * (size_t)(sz_w > 0 ? sz_w : 1));
  F = (double*)malloc(sizeof(double) * GIDSYM_T * 45);
  M = (double*)malloc(sizeof(double) * GIDSYM_T * 45);
  failures = !iw || !w || !F || !M;
  gidsym_in[full_body_IN_p] = (double*)malloc(sizeof gidsym_x_p);
  if (gidsym_in[full_body_IN_p])
    memcpy(gidsym_in[full_body_IN_p], gidsym_x_p, sizeof gidsym_x_p);
  else
    failures = 1;
  gidsym_in[full_body_IN_pddot] = (double*)malloc(sizeof gidsym_x_pddot);
  if (gidsym_in[full_body_IN_pddot])
    memcpy(gidsym_in[full_body_IN_pddot], gidsym_x_pddot, sizeof gidsym_x_pddot);
  else
    failures = 1;
  gidsym_in[full_body_IN_q] = (double*)malloc(sizeof gidsym_x_q);
  if (gidsym_in[full_body_IN_q])
    memcpy(gidsym_in[full_body_IN_q], gidsym_x_q, sizeof gidsym_x_q);
  else
    failures = 1;
  gidsym_in[full_body_IN_qdot] = (double*)malloc(sizeof gidsym_x_qdot);
  if (gidsym_in[full_body_IN_qdot])
    memcpy(gidsym_in[full_body_IN_qdot], gidsym_x_qdot, sizeof gidsym_x_qdot);
  else
    failures = 1;
  gidsym_in[full_body_IN_qddot] = (double*)malloc(sizeof gidsym_x_qddot);
  if (gidsym_in[full_body_IN_qddot])
    memcpy(gidsym_in[full_body_IN_qddot], gidsym_x_qddot, sizeof gidsym_x_qddot);
  else
    failures = 1;
  gidsym_in[full_body_IN_gravity] = (double*)malloc(sizeof gidsym_x_gravity);
  if (gidsym_in[full_body_IN_gravity])
    memcpy(gidsym_in[full_body_IN_gravity], gidsym_x_gravity, sizeof gidsym_x_gravity);
  else
    failures = 1;
  gidsym_in[full_body_IN_mass] = (double*)malloc(sizeof gidsym_x_mass);
  if (gidsym_in[full_body_IN_mass])
    memcpy(gidsym_in[full_body_IN_mass], gidsym_x_mass, sizeof gidsym_x_mass);
  else
    failures = 1;
  gidsym_in[full_body_IN_com] = (double*)malloc(sizeof gidsym_x_com);
  if (gidsym_in[full_body_IN_com])
    memcpy(gidsym_in[full_body_IN_com], gidsym_x_com, sizeof gidsym_x_com);
  else
    failures = 1;
  gidsym_in[full_body_IN_inertia] = (double*)malloc(sizeof gidsym_x_inertia);
  if (gidsym_in[full_body_IN_inertia])
    memcpy(gidsym_in[full_body_IN_inertia], gidsym_x_inertia, sizeof gidsym_x_inertia);
  else
    failures = 1;
  gidsym_in[full_body_IN_cop_plate_r] = (double*)malloc(sizeof gidsym_x_cop_plate_r);
  if (gidsym_in[full_body_IN_cop_plate_r])
    memcpy(gidsym_in[full_body_IN_cop_plate_r], gidsym_x_cop_plate_r, sizeof gidsym_x_cop_plate_r);
  else
    failures = 1;
  gidsym_in[full_body_IN_grf_plate_r] = (double*)malloc(sizeof gidsym_x_grf_plate_r);
  if (gidsym_in[full_body_IN_grf_plate_r])
    memcpy(gidsym_in[full_body_IN_grf_plate_r], gidsym_x_grf_plate_r, sizeof gidsym_x_grf_plate_r);
  else
    failures = 1;
  gidsym_in[full_body_IN_grm_plate_r] = (double*)malloc(sizeof gidsym_x_grm_plate_r);
  if (gidsym_in[full_body_IN_grm_plate_r])
    memcpy(gidsym_in[full_body_IN_grm_plate_r], gidsym_x_grm_plate_r, sizeof gidsym_x_grm_plate_r);
  else
    failures = 1;
  gidsym_in[full_body_IN_cop_plate_l] = (double*)malloc(sizeof gidsym_x_cop_plate_l);
  if (gidsym_in[full_body_IN_cop_plate_l])
    memcpy(gidsym_in[full_body_IN_cop_plate_l], gidsym_x_cop_plate_l, sizeof gidsym_x_cop_plate_l);
  else
    failures = 1;
  gidsym_in[full_body_IN_grf_plate_l] = (double*)malloc(sizeof gidsym_x_grf_plate_l);
  if (gidsym_in[full_body_IN_grf_plate_l])
    memcpy(gidsym_in[full_body_IN_grf_plate_l], gidsym_x_grf_plate_l, sizeof gidsym_x_grf_plate_l);
  else
    failures = 1;
  gidsym_in[full_body_IN_grm_plate_l] = (double*)malloc(sizeof gidsym_x_grm_plate_l);
  if (gidsym_in[full_body_IN_grm_plate_l])
    memcpy(gidsym_in[full_body_IN_grm_plate_l], gidsym_x_grm_plate_l, sizeof gidsym_x_grm_plate_l);
  else
    failures = 1;
  if (failures) {
    printf("check: out of memory\n");
    goto done;
  }
  /* Unit quaternions (the example's are rounded to 9 digits) and rates consistent with |q| = 1:
   * q.qdot = 0 and q.qddot + |qdot|^2 = 0, the first two derivatives of |q|^2 = 1. Off them (by
   * the rounding, ~1e-9) the paper form, whose terms hold on that manifold only, departs from
   * W = Y pi + W_loads by ~1e-12 |W| while the lean form does not. */
  for (t = 0; t < GIDSYM_T * 15; ++t) {
    double* q = gidsym_in[full_body_IN_q] + 4 * t;
    double* qd = gidsym_in[full_body_IN_qdot] + 4 * t;
    double* qdd = gidsym_in[full_body_IN_qddot] + 4 * t;
    double s = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), a, b;
    for (i = 0; i < 4; ++i) q[i] /= s;
    a = q[0] * qd[0] + q[1] * qd[1] + q[2] * qd[2] + q[3] * qd[3];
    for (i = 0; i < 4; ++i) qd[i] -= a * q[i];
    b = q[0] * qdd[0] + q[1] * qdd[1] + q[2] * qdd[2] + q[3] * qdd[3] + qd[0] * qd[0] + qd[1] * qd[1] + qd[2] * qd[2] +
        qd[3] * qd[3];
    for (i = 0; i < 4; ++i) qdd[i] -= b * q[i];
  }
  failures += gidsym_check_full_body_jacobian_bsp(F, M, iw, w);
  failures += gidsym_check_full_body_jacobian_kinematics(F, M, iw, w);
  failures += gidsym_check_full_body_jacobian_loads(F, M, iw, w);
  failures += gidsym_check_regressor(F, M, iw, w);
  printf("%s: %d check(s) failed\n", failures ? "FAILED" : "ok", failures);
done:
  free(iw);
  free(w);
  free(F);
  free(M);
  for (i = 0; i < full_body_N_IN; ++i) free(gidsym_in[i]);
  return failures ? 1 : 0;
}
