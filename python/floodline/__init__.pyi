# Type stubs of the floodline Python module (docs/python.md). Units are in the names: m, t, deg, rad, s.
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Progress = Callable[[str, int, int], Any]

class InputError(ValueError):
    """Bad input: the message names the file, line or key, what is wrong, and how to fix it."""

class Hull:
    @staticmethod
    def box(length_m: float, breadth_m: float, depth_m: float) -> Hull: ...
    @staticmethod
    def wigley(length_m: float = ..., breadth_m: float = ..., draft_m: float = ..., depth_m: float = ...,
               stations: int = ..., waterlines: int = ...) -> Hull: ...
    @staticmethod
    def from_mesh(vertices: ArrayLike, faces: ArrayLike, lpp_m: Optional[float] = ...,
                  breadth_m: Optional[float] = ...) -> Hull: ...
    @staticmethod
    def from_offsets(x_m: ArrayLike, z_m: ArrayLike, half_breadth_m: ArrayLike,
                     lpp_m: Optional[float] = ...) -> Hull: ...
    @property
    def triangles(self) -> int: ...
    @property
    def volume_m3(self) -> float: ...
    @property
    def length_m(self) -> float: ...
    @property
    def breadth_m(self) -> float: ...
    @property
    def depth_m(self) -> float: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.int32]: ...

class Hydrostatics:
    draft_m: float
    heel_deg: float
    trim_m: float
    status: str
    volume_m3: float
    displacement_t: float
    lcb_m: float
    tcb_m: float
    kb_m: float
    waterplane_area_m2: float
    lcf_m: float
    tcf_m: float
    it_m4: float
    il_m4: float
    bmt_m: float
    bml_m: float
    kmt_m: float
    kml_m: float
    tpc_t_per_cm: float
    mct_tm_per_cm: float
    lwl_m: float
    bwl_m: float
    cb: float
    cp: float
    cm: float
    cwp: float
    wetted_area_m2: float
    midship_area_m2: float
    def to_dict(self) -> Dict[str, Any]: ...

class HydrostaticTable:
    rows: List[Hydrostatics]
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Hydrostatics: ...
    def __getattr__(self, name: str) -> npt.NDArray[np.float64]: ...
    def to_dict(self) -> List[Dict[str, Any]]: ...
    def to_dataframe(self) -> Any: ...

class Equilibrium:
    status: str
    draft_m: Optional[float]  # None on its side or on end
    draft_aft_m: Optional[float]
    draft_fwd_m: Optional[float]
    heel_deg: float
    trim_m: Optional[float]
    gm_m: float
    gm_solid_m: float
    gml_m: float
    displacement_t: float
    free_surface_moment_tm: float
    kg_m: float
    centre_of_gravity_m: Tuple[float, float, float]
    def to_dict(self) -> Dict[str, Any]: ...

class Ship:
    name: str
    source_path: str
    hull: Hull
    loadcases: List[str]
    damage_cases: Dict[str, List[str]]
    compartments: List[Dict[str, Any]]
    openings: List[Dict[str, Any]]
    warnings: List[str]
    def write(self, path: str) -> None: ...
    def with_tank_fill(self, loadcase: str, tank: str, *, fraction: Optional[float] = ...,
                       volume_m3: Optional[float] = ...) -> Ship: ...
    def with_planes(self, parameters: Sequence[StudyParameter], values: ArrayLike, keep: str = ...) -> Ship: ...

def load_ship(path: str) -> Ship: ...

@overload
def hydrostatics(hull_or_ship: Union[Hull, Ship], draft_m: float, heel_deg: float = ...,
                 trim_m: float = ...) -> Hydrostatics: ...
@overload
def hydrostatics(hull_or_ship: Union[Hull, Ship], draft_m: ArrayLike, heel_deg: float = ...,
                 trim_m: float = ...) -> HydrostaticTable: ...
def equilibrium(ship: Ship, loadcase: str) -> Equilibrium: ...

class LoadCase:
    loadcase: Dict[str, Any]
    equilibrium: Dict[str, Any]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_dataframe(self) -> Any: ...

def loadcase(ship: Ship, name: str) -> LoadCase: ...

class GzCurve:
    loadcase: str
    damage: Optional[str]
    heel_deg: npt.NDArray[np.float64]
    gz_m: npt.NDArray[np.float64]
    points_status: List[str]
    equilibrium: Optional[Equilibrium]
    gz_max_m: float
    heel_at_gz_max_deg: float
    range_deg: float
    vanishing_angle_deg: float
    status: str
    def to_dict(self) -> Dict[str, Any]: ...
    def to_dataframe(self) -> Any: ...

def gz_curve(ship_or_hull: Union[Ship, Hull], loadcase: Optional[str] = ..., heels_deg: Iterable[float] = ...,
             damage: Optional[str] = ..., *, displacement_t: Optional[float] = ...,
             centre_of_gravity_m: Optional[Sequence[float]] = ...) -> GzCurve: ...
def kn(hull_or_ship: Union[Hull, Ship], displacements_t: ArrayLike, heels_deg: ArrayLike,
       lcg_m: Optional[float] = ...) -> npt.NDArray[np.float64]: ...

class Record:
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, key: str) -> Any: ...
    def keys(self) -> Any: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_dataframe(self) -> Any: ...

class DamageResult(Record): ...
class IndexResult(Record):
    attained_index: float
    required_index: float
    passes: bool
    cases: List[Dict[str, Any]]
class IntactCriteria(Record): ...

def damage(ship: Ship, loadcase: str, case: str, method: str = ..., tanks_keep_liquid: bool = ...) -> DamageResult: ...
def cases(ship: Ship) -> List[Dict[str, Any]]: ...
def index(ship: Ship, edition: Optional[str] = ..., threads: int = ..., progress: Optional[Progress] = ...,
          cache: Optional[FloodingCache] = ..., full_curves: bool = ...) -> IndexResult: ...

class GmTable:
    damaged_gm: str
    loadcases: List[str]
    intact_gm_m: npt.NDArray[np.float64]
    damage_cases: List[str]
    compartments: List[str]
    gm_m: npt.NDArray[np.float64]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_dataframe(self) -> Any: ...

def gm_table(ship: Ship, which: str = ...) -> GmTable: ...
def intact(ship: Ship, loadcase: str) -> IntactCriteria: ...

class FloodingCache:
    def __init__(self) -> None: ...

class StudyParameter:
    name: str
    kind: str
    base_m: float
    lower_m: float
    upper_m: float
    first_zone: int
    last_zone: int

def transverse_bulkhead(name: str, x_m: float, range_m: Tuple[float, float]) -> StudyParameter: ...
def longitudinal_bulkhead(name: str, y_m: float, range_m: Tuple[float, float],
                          zones: Tuple[int, int] = ...) -> StudyParameter: ...
def deck(name: str, z_m: float, range_m: Tuple[float, float]) -> StudyParameter: ...

class StudyPoint:
    parameters: Dict[str, float]
    valid: bool
    message: str
    status: str
    attained_index: float
    required_index: float
    partial_indices: Dict[str, float]
    partial_floors: Dict[str, float]
    passes: bool
    reason: str
    flooding_calculations: int
    flooding_calculations_reused: int
    seconds: float
    change: Optional[Dict[str, float]]
    def to_dict(self) -> Dict[str, Any]: ...

class Study:
    parameters: List[StudyParameter]
    base: StudyPoint
    points: List[StudyPoint]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_dataframe(self) -> Any: ...

def evaluate(ship: Ship, parameters: Sequence[StudyParameter], values: Sequence[float], keep: str = ...,
             cache: Optional[FloodingCache] = ..., threads: int = ..., progress: Optional[Progress] = ...) -> StudyPoint: ...
def sweep(ship: Ship, parameters: Sequence[StudyParameter], *, grid: Optional[Dict[str, int]] = ...,
          points: Optional[Sequence[Dict[str, float]]] = ..., lhs: Optional[int] = ..., seed: int = ...,
          keep: str = ..., cache: Optional[FloodingCache] = ..., threads: int = ...,
          progress: Optional[Progress] = ...) -> Study: ...
def optimise(ship: Ship, parameters: Sequence[StudyParameter], *, maximise: Optional[str] = ...,
             minimise: Optional[str] = ..., subject_to_passes: bool = ..., max_evaluations: int = ...,
             x_tolerance_m: float = ..., keep: str = ..., cache: Optional[FloodingCache] = ..., threads: int = ...,
             progress: Optional[Progress] = ...) -> Dict[str, Any]: ...
def load_study(path: str, ship: Ship) -> Dict[str, Any]: ...

def floquet(alpha: float, gamma: float, mu: float = ..., steps: int = ...) -> Record: ...
def ince_strutt(alphas: ArrayLike, gammas: ArrayLike, mu: float = ..., ship_terms: bool = ..., zeta: float = ...,
                steps: int = ..., threads: int = ..., progress: Optional[Progress] = ...) -> npt.NDArray[np.float64]: ...

class RollModel:
    damping_per_s: float
    c1: float
    c3: float
    c5: float
    parametric: float
    forcing: float
    frequency_rad_s: float
    bias: float
    capsize_angle_rad: float
    @staticmethod
    def linear(omega0_rad_s: float, zeta: float = ...) -> RollModel: ...
    @staticmethod
    def softening_cubic(omega0_rad_s: float, vanishing_angle_rad: float, damping_per_s: float = ...) -> RollModel: ...
    @staticmethod
    def quintic(omega0_rad_s: float, phi1_rad: float, phi2_rad: float, damping_per_s: float = ...) -> RollModel: ...
    @staticmethod
    def from_ship(ship: Ship, loadcase: str, omega_rad_s: float, damage: Optional[str] = ...) -> RollModel: ...
    def restoring(self, phi_rad: float) -> float: ...

def simulate(model: RollModel, phi0_rad: float = ..., rate0_rad_s: float = ..., periods: float = ...,
             samples_per_period: int = ...) -> Dict[str, Any]: ...
def poincare(model: RollModel, phi0_rad: float = ..., rate0_rad_s: float = ..., transient: int = ...,
             count: int = ...) -> npt.NDArray[np.float64]: ...
def lyapunov(model: RollModel, phi0_rad: float = ..., rate0_rad_s: float = ..., transient: int = ...,
             periods: int = ..., steps_per_period: int = ...) -> Dict[str, Any]: ...
def basin(model: RollModel, phi_rad: ArrayLike, rate_rad_s: ArrayLike, periods: int = ..., steps_per_period: int = ...,
          threads: int = ..., progress: Optional[Progress] = ...) -> npt.NDArray[np.bool_]: ...
def integrity(model: RollModel, phi_rad: ArrayLike, rate_rad_s: ArrayLike, forcings: ArrayLike, periods: int = ...,
              steps_per_period: int = ..., threads: int = ...) -> Dict[str, npt.NDArray[np.float64]]: ...
def gamma(table: Union[GmTable, Ship], alpha: float, which: str = ...) -> List[Dict[str, Any]]: ...
def mathieu(ship: Ship, loadcase: str, omega_rad_s: float, damage: Optional[str] = ...) -> Record: ...
def roll_damping(*, lpp_m: float, beam_m: float, draft_m: float, cb: float, cm: float, og_m: float, phi_deg: float,
                 omega_rad_s: float, bilge_keel_length_m: float = ..., bilge_keel_height_m: float = ...,
                 speed_m_s: float = ..., nu_m2_s: float = ..., wetted_area_m2: float = ...) -> Record: ...
def ship_roll(ship: Ship, loadcase: str, damage: Optional[str] = ...,
              amplitude_deg: Optional[float] = ...) -> Record: ...
def waves(ship: Ship, loadcase: str, wavelength_m: float, height_m: float, crests: Iterable[float] = ...,
          heels_deg: Iterable[float] = ..., profile: str = ..., threads: int = ...) -> Record: ...
def criteria(ship: Ship, loadcase: str, speed_kn: Optional[float] = ..., full_draught_m: Optional[float] = ...,
             threads: int = ...) -> Record: ...
def roll_in_waves(ship: Ship, loadcase: str, wavelength_m: float, height_m: float, *,
                  omega_rad_s: Optional[float] = ..., speed_kn: Optional[float] = ..., heading: str = ...,
                  profile: str = ..., crests: int = ..., heel_step_deg: float = ..., heel_extent_deg: float = ...,
                  crest0: float = ..., phi0_deg: float = ..., rate0_deg_s: float = ..., periods: float = ...,
                  samples: int = ..., skip: int = ..., threads: int = ...) -> Record: ...
