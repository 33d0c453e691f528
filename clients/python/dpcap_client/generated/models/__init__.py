""" Contains all the data models used in inputs/outputs """

from .actuator_type import ActuatorType
from .adaptive_summary import AdaptiveSummary
from .axes import Axes
from .axis import Axis
from .best_heading import BestHeading
from .best_heading_case import BestHeadingCase
from .best_heading_failure import BestHeadingFailure
from .capability_polar import CapabilityPolar
from .case import Case
from .case_operability import CaseOperability
from .case_record import CaseRecord
from .case_result import CaseResult
from .cases_format import CasesFormat
from .columns import Columns
from .compare_side import CompareSide
from .comparison import Comparison
from .condition_shares import ConditionShares
from .convention import Convention
from .convention_choice import ConventionChoice
from .create_vessel_body import CreateVesselBody
from .deviation_statistics import DeviationStatistics
from .direction_detail import DirectionDetail
from .direction_limit import DirectionLimit
from .dynamic_factors import DynamicFactors
from .edition import Edition
from .envelope import Envelope
from .environment_doc import EnvironmentDoc
from .external_force import ExternalForce
from .failure import Failure
from .failure_operability import FailureOperability
from .failure_outcome import FailureOutcome
from .failure_spec import FailureSpec
from .field_problem import FieldProblem
from .figure import Figure
from .file_conventions import FileConventions
from .format_ import Format
from .group_shares import GroupShares
from .heading_utilisation import HeadingUtilisation
from .health import Health
from .hindcast_doc import HindcastDoc
from .hindcast_summary import HindcastSummary
from .hull_summary import HullSummary
from .job_accepted import JobAccepted
from .job_doc import JobDoc
from .job_doc_request import JobDocRequest
from .job_doc_summary_type_0 import JobDocSummaryType0
from .job_event import JobEvent
from .job_kind import JobKind
from .job_level_3 import JobLevel3
from .job_polar import JobPolar
from .job_status import JobStatus
from .least import Least
from .least_power import LeastPower
from .level_1_format import Level1Format
from .level_1_objective import Level1Objective
from .level_1_report import Level1Report
from .level_2_report import Level2Report
from .level_2_site_objective import Level2SiteObjective
from .level_3_case import Level3Case
from .level_3_case_result import Level3CaseResult
from .level_3_condition import Level3Condition
from .level_3_failure import Level3Failure
from .level_3_objective import Level3Objective
from .level_3_options import Level3Options
from .level_3_report import Level3Report
from .level_3_report_statistics import Level3ReportStatistics
from .level_3_request import Level3Request
from .level_3_search import Level3Search
from .level_3_search_case import Level3SearchCase
from .level_3_tag import Level3Tag
from .link import Link
from .load_comparison import LoadComparison
from .load_set import LoadSet
from .method import Method
from .notation_target import NotationTarget
from .numbers import Numbers
from .objective_name import ObjectiveName
from .offsets import Offsets
from .operability import Operability
from .operability_chunk_case import OperabilityChunkCase
from .operability_job_options import OperabilityJobOptions
from .operability_job_options_headings_deg_type_1 import OperabilityJobOptionsHeadingsDegType1
from .operability_job_options_site import OperabilityJobOptionsSite
from .operability_job_request import OperabilityJobRequest
from .operability_objective import OperabilityObjective
from .operability_report import OperabilityReport
from .operability_tag import OperabilityTag
from .parameter_doc import ParameterDoc
from .polar_level_1 import PolarLevel1
from .problem_body import ProblemBody
from .progress import Progress
from .purged import Purged
from .put_vessel_body import PutVesselBody
from .read_options import ReadOptions
from .refinement import Refinement
from .relation_row import RelationRow
from .rerun_body import RerunBody
from .revision_entry import RevisionEntry
from .revision_list import RevisionList
from .scenario_case import ScenarioCase
from .scenario_case_summary import ScenarioCaseSummary
from .scenario_request import ScenarioRequest
from .scenario_request_scenario_type_0 import ScenarioRequestScenarioType0
from .scenario_request_scenario_type_1 import ScenarioRequestScenarioType1
from .scenario_tag import ScenarioTag
from .sensor_spec import SensorSpec
from .series_doc import SeriesDoc
from .site_cell import SiteCell
from .site_doc import SiteDoc
from .site_failure import SiteFailure
from .site_limits import SiteLimits
from .site_limits_body import SiteLimitsBody
from .site_limits_doc import SiteLimitsDoc
from .site_worst_case import SiteWorstCase
from .skipped import Skipped
from .spectrum_type_0 import SpectrumType0
from .spectrum_type_0_kind import SpectrumType0Kind
from .spectrum_type_1 import SpectrumType1
from .spectrum_type_1_kind import SpectrumType1Kind
from .spectrum_type_2 import SpectrumType2
from .spectrum_type_2_kind import SpectrumType2Kind
from .static_polar_doc import StaticPolarDoc
from .statistics import Statistics
from .stored_revision import StoredRevision
from .study_axis import StudyAxis
from .study_axis_values_type_1 import StudyAxisValuesType1
from .study_report import StudyReport
from .study_request import StudyRequest
from .study_request_directions_deg_type_1 import StudyRequestDirectionsDegType1
from .study_request_headings_deg_type_1 import StudyRequestHeadingsDegType1
from .study_tag import StudyTag
from .study_variant_case import StudyVariantCase
from .sweep_case import SweepCase
from .sweep_request import SweepRequest
from .sweep_request_criteria_type_0 import SweepRequestCriteriaType0
from .sweep_request_directions_deg_type_1 import SweepRequestDirectionsDegType1
from .sweep_request_speeds_kn_type_1 import SweepRequestSpeedsKnType1
from .sweep_tag import SweepTag
from .switchboard_at_limit import SwitchboardAtLimit
from .table_format import TableFormat
from .target_type_1 import TargetType1
from .target_type_2 import TargetType2
from .thruster_at_limit import ThrusterAtLimit
from .thruster_summary import ThrusterSummary
from .tornado import Tornado
from .tornado_bar import TornadoBar
from .utilisation_doc import UtilisationDoc
from .variant import Variant
from .variant_values import VariantValues
from .vessel_rerun import VesselRerun
from .vessel_revision import VesselRevision
from .vessel_revision_vessel import VesselRevisionVessel
from .vessel_summary import VesselSummary
from .wave_spectrum_type_0 import WaveSpectrumType0
from .wave_spectrum_type_0_kind import WaveSpectrumType0Kind
from .wave_spectrum_type_1 import WaveSpectrumType1
from .wave_spectrum_type_1_kind import WaveSpectrumType1Kind
from .weather_input import WeatherInput
from .window import Window
from .windows import Windows
from .worker_list import WorkerList
from .worst_case import WorstCase

__all__ = (
    "ActuatorType",
    "AdaptiveSummary",
    "Axes",
    "Axis",
    "BestHeading",
    "BestHeadingCase",
    "BestHeadingFailure",
    "CapabilityPolar",
    "Case",
    "CaseOperability",
    "CaseRecord",
    "CaseResult",
    "CasesFormat",
    "Columns",
    "CompareSide",
    "Comparison",
    "ConditionShares",
    "Convention",
    "ConventionChoice",
    "CreateVesselBody",
    "DeviationStatistics",
    "DirectionDetail",
    "DirectionLimit",
    "DynamicFactors",
    "Edition",
    "Envelope",
    "EnvironmentDoc",
    "ExternalForce",
    "Failure",
    "FailureOperability",
    "FailureOutcome",
    "FailureSpec",
    "FieldProblem",
    "Figure",
    "FileConventions",
    "Format",
    "GroupShares",
    "HeadingUtilisation",
    "Health",
    "HindcastDoc",
    "HindcastSummary",
    "HullSummary",
    "JobAccepted",
    "JobDoc",
    "JobDocRequest",
    "JobDocSummaryType0",
    "JobEvent",
    "JobKind",
    "JobLevel3",
    "JobPolar",
    "JobStatus",
    "Least",
    "LeastPower",
    "Level1Format",
    "Level1Objective",
    "Level1Report",
    "Level2Report",
    "Level2SiteObjective",
    "Level3Case",
    "Level3CaseResult",
    "Level3Condition",
    "Level3Failure",
    "Level3Objective",
    "Level3Options",
    "Level3Report",
    "Level3ReportStatistics",
    "Level3Request",
    "Level3Search",
    "Level3SearchCase",
    "Level3Tag",
    "Link",
    "LoadComparison",
    "LoadSet",
    "Method",
    "NotationTarget",
    "Numbers",
    "ObjectiveName",
    "Offsets",
    "Operability",
    "OperabilityChunkCase",
    "OperabilityJobOptions",
    "OperabilityJobOptionsHeadingsDegType1",
    "OperabilityJobOptionsSite",
    "OperabilityJobRequest",
    "OperabilityObjective",
    "OperabilityReport",
    "OperabilityTag",
    "ParameterDoc",
    "PolarLevel1",
    "ProblemBody",
    "Progress",
    "Purged",
    "PutVesselBody",
    "ReadOptions",
    "Refinement",
    "RelationRow",
    "RerunBody",
    "RevisionEntry",
    "RevisionList",
    "ScenarioCase",
    "ScenarioCaseSummary",
    "ScenarioRequest",
    "ScenarioRequestScenarioType0",
    "ScenarioRequestScenarioType1",
    "ScenarioTag",
    "SensorSpec",
    "SeriesDoc",
    "SiteCell",
    "SiteDoc",
    "SiteFailure",
    "SiteLimits",
    "SiteLimitsBody",
    "SiteLimitsDoc",
    "SiteWorstCase",
    "Skipped",
    "SpectrumType0",
    "SpectrumType0Kind",
    "SpectrumType1",
    "SpectrumType1Kind",
    "SpectrumType2",
    "SpectrumType2Kind",
    "StaticPolarDoc",
    "Statistics",
    "StoredRevision",
    "StudyAxis",
    "StudyAxisValuesType1",
    "StudyReport",
    "StudyRequest",
    "StudyRequestDirectionsDegType1",
    "StudyRequestHeadingsDegType1",
    "StudyTag",
    "StudyVariantCase",
    "SweepCase",
    "SweepRequest",
    "SweepRequestCriteriaType0",
    "SweepRequestDirectionsDegType1",
    "SweepRequestSpeedsKnType1",
    "SweepTag",
    "SwitchboardAtLimit",
    "TableFormat",
    "TargetType1",
    "TargetType2",
    "ThrusterAtLimit",
    "ThrusterSummary",
    "Tornado",
    "TornadoBar",
    "UtilisationDoc",
    "Variant",
    "VariantValues",
    "VesselRerun",
    "VesselRevision",
    "VesselRevisionVessel",
    "VesselSummary",
    "WaveSpectrumType0",
    "WaveSpectrumType0Kind",
    "WaveSpectrumType1",
    "WaveSpectrumType1Kind",
    "WeatherInput",
    "Window",
    "Windows",
    "WorkerList",
    "WorstCase",
)
