"""What type checkers and editors see of the package: the API of workbench/api.py (at run
time ``__init__.py`` imports it on first use; see there)."""

from workbench.api import Audit as Audit
from workbench.api import ConditionResults as ConditionResults
from workbench.api import InputError as InputError
from workbench.api import Reports as Reports
from workbench.api import Results as Results
from workbench.api import Sweep as Sweep
from workbench.api import Uncertainty as Uncertainty
from workbench.api import WorkbenchError as WorkbenchError
from workbench.api import audit as audit
from workbench.api import check as check
from workbench.api import embedded_aircraft as embedded_aircraft
from workbench.api import load_aircraft as load_aircraft
from workbench.api import load_catalogue as load_catalogue
from workbench.api import report as report
from workbench.api import sweep as sweep
from workbench.api import uncertainty as uncertainty
from workbench.api import write_results as write_results

__version__: str
__all__: list[str]
