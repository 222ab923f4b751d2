# Type stubs of the package wavetank.
from wavetank import analysis as analysis
from wavetank import pipeline as pipeline
from wavetank import solver as solver
from wavetank import theory as theory
from wavetank._errors import Error as Error
from wavetank._errors import InputError as InputError
from wavetank._errors import RunError as RunError
from wavetank._errors import RunInterrupted as RunInterrupted
from wavetank._errors import SimulationError as SimulationError

__version__: str
have_cuda: bool
have_tracking: bool
