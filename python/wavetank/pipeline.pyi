# Type stubs of wavetank.pipeline (the C++ pipeline library).
import os
from typing import Any, Callable

def run(campaign: str | os.PathLike[str], out: str | os.PathLike[str], *,
        profile: str = "quick", force: bool = False, threads: int = 2, device: str = "cpu",
        progress: Callable[[dict[str, Any]], None] | None = None) -> dict[str, Any]: ...
