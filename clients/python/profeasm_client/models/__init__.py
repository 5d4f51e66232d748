""" Contains all the data models used in inputs/outputs """

from .clamp import Clamp
from .clamp_reason import ClampReason
from .coverage import Coverage
from .coverage_falls_alone_item import CoverageFallsAloneItem
from .coverage_falls_alone_item_kind import CoverageFallsAloneItemKind
from .coverage_interpolations_item import CoverageInterpolationsItem
from .coverage_primitives_item import CoveragePrimitivesItem
from .effective_evaluation_params import EffectiveEvaluationParams
from .effective_evaluation_params_axis import EffectiveEvaluationParamsAxis
from .effective_params import EffectiveParams
from .effective_params_axis import EffectiveParamsAxis
from .evaluation import Evaluation
from .evaluation_page import EvaluationPage
from .evaluation_params import EvaluationParams
from .evaluation_params_axis import EvaluationParamsAxis
from .evaluation_point import EvaluationPoint
from .evaluation_request import EvaluationRequest
from .evaluation_scores import EvaluationScores
from .experiment import Experiment
from .experiment_figure import ExperimentFigure
from .experiment_figure_kind import ExperimentFigureKind
from .experiment_options import ExperimentOptions
from .experiment_page import ExperimentPage
from .experiment_progress import ExperimentProgress
from .experiment_report import ExperimentReport
from .experiment_request import ExperimentRequest
from .experiment_stage import ExperimentStage
from .export_candidate import ExportCandidate
from .fall_axis import FallAxis
from .fidelity_agreement import FidelityAgreement
from .field_error import FieldError
from .generate import Generate
from .generate_order import GenerateOrder
from .get_docs_asset_asset import GetDocsAssetAsset
from .health import Health
from .held_out import HeldOut
from .held_out_fold import HeldOutFold
from .import_report import ImportReport
from .import_report_format import ImportReportFormat
from .interpolation_profile import InterpolationProfile
from .job import Job
from .job_kind import JobKind
from .job_page import JobPage
from .job_status import JobStatus
from .jobs_progress import JobsProgress
from .keyframe import Keyframe
from .keyframe_joints import KeyframeJoints
from .log_in_web_body import LogInWebBody
from .model import Model
from .new_primitive import NewPrimitive
from .new_robot import NewRobot
from .new_robot_initial_pose_type_0 import NewRobotInitialPoseType0
from .new_trial import NewTrial
from .prediction_params import PredictionParams
from .prediction_params_axis import PredictionParamsAxis
from .prediction_request import PredictionRequest
from .prediction_request_missing import PredictionRequestMissing
from .prediction_response import PredictionResponse
from .prediction_result import PredictionResult
from .primitive import Primitive
from .primitive_page import PrimitivePage
from .problem import Problem
from .queued_jobs import QueuedJobs
from .readiness import Readiness
from .recording import Recording
from .recording_key_type_0 import RecordingKeyType0
from .recording_key_type_0_kind import RecordingKeyType0Kind
from .recording_key_type_1 import RecordingKeyType1
from .recording_kind import RecordingKind
from .recording_page import RecordingPage
from .recording_summary import RecordingSummary
from .recording_upload import RecordingUpload
from .repair import Repair
from .repair_request import RepairRequest
from .repair_request_order import RepairRequestOrder
from .repair_response import RepairResponse
from .repair_runs import RepairRuns
from .result_field import ResultField
from .risk_report import RiskReport
from .robot import Robot
from .robot_initial_pose_type_0 import RobotInitialPoseType0
from .robot_page import RobotPage
from .search_request import SearchRequest
from .search_request_order import SearchRequestOrder
from .search_response import SearchResponse
from .search_result import SearchResult
from .sequence_agreement import SequenceAgreement
from .sequence_risk import SequenceRisk
from .sequence_truth import SequenceTruth
from .simulation_request import SimulationRequest
from .single_runs import SingleRuns
from .source import Source
from .storage_wait import StorageWait
from .tally import Tally
from .timeline_candidate import TimelineCandidate
from .topic_candidate import TopicCandidate
from .trial import Trial
from .trial_page import TrialPage
from .trial_source import TrialSource
from .trial_with_angles import TrialWithAngles
from .unsafe_segment import UnsafeSegment
from .upload_recording_delimiter import UploadRecordingDelimiter

__all__ = (
    "Clamp",
    "ClampReason",
    "Coverage",
    "CoverageFallsAloneItem",
    "CoverageFallsAloneItemKind",
    "CoverageInterpolationsItem",
    "CoveragePrimitivesItem",
    "EffectiveEvaluationParams",
    "EffectiveEvaluationParamsAxis",
    "EffectiveParams",
    "EffectiveParamsAxis",
    "Evaluation",
    "EvaluationPage",
    "EvaluationParams",
    "EvaluationParamsAxis",
    "EvaluationPoint",
    "EvaluationRequest",
    "EvaluationScores",
    "Experiment",
    "ExperimentFigure",
    "ExperimentFigureKind",
    "ExperimentOptions",
    "ExperimentPage",
    "ExperimentProgress",
    "ExperimentReport",
    "ExperimentRequest",
    "ExperimentStage",
    "ExportCandidate",
    "FallAxis",
    "FidelityAgreement",
    "FieldError",
    "Generate",
    "GenerateOrder",
    "GetDocsAssetAsset",
    "Health",
    "HeldOut",
    "HeldOutFold",
    "ImportReport",
    "ImportReportFormat",
    "InterpolationProfile",
    "Job",
    "JobKind",
    "JobPage",
    "JobsProgress",
    "JobStatus",
    "Keyframe",
    "KeyframeJoints",
    "LogInWebBody",
    "Model",
    "NewPrimitive",
    "NewRobot",
    "NewRobotInitialPoseType0",
    "NewTrial",
    "PredictionParams",
    "PredictionParamsAxis",
    "PredictionRequest",
    "PredictionRequestMissing",
    "PredictionResponse",
    "PredictionResult",
    "Primitive",
    "PrimitivePage",
    "Problem",
    "QueuedJobs",
    "Readiness",
    "Recording",
    "RecordingKeyType0",
    "RecordingKeyType0Kind",
    "RecordingKeyType1",
    "RecordingKind",
    "RecordingPage",
    "RecordingSummary",
    "RecordingUpload",
    "Repair",
    "RepairRequest",
    "RepairRequestOrder",
    "RepairResponse",
    "RepairRuns",
    "ResultField",
    "RiskReport",
    "Robot",
    "RobotInitialPoseType0",
    "RobotPage",
    "SearchRequest",
    "SearchRequestOrder",
    "SearchResponse",
    "SearchResult",
    "SequenceAgreement",
    "SequenceRisk",
    "SequenceTruth",
    "SimulationRequest",
    "SingleRuns",
    "Source",
    "StorageWait",
    "Tally",
    "TimelineCandidate",
    "TopicCandidate",
    "Trial",
    "TrialPage",
    "TrialSource",
    "TrialWithAngles",
    "UnsafeSegment",
    "UploadRecordingDelimiter",
)
