"""Campaigns (the C++ library pipeline): ``run`` runs a campaign TOML file as
``wavetank pipeline`` does and returns its summary as a dict."""

import json
import os

from wavetank._core import pipeline as _pl

__all__ = ["run"]


def run(campaign, out, *, profile="quick", force=False, threads=2, device="cpu", progress=None):
    """Runs the campaign file ``campaign`` into the folder ``out`` (OUT/index.html, the stage
    folders, OUT/summary.json), skipping stages whose inputs have not changed unless
    ``force``. ``progress(dict)`` receives the events (stage, index, count, text, finished,
    state). Returns a dict: ``ok`` (no stage failed), ``stages`` (name, state, message,
    seconds [s]), ``offsets`` (the time alignment of each record [s]), ``report`` and
    ``summary_path`` (paths) and ``summary`` (summary.json as a dict). A stage that fails does
    not raise: it is in ``stages`` with its reason; a bad campaign file raises InputError.
    The GIL is released while it works. Ctrl-C (KeyboardInterrupt) stops an SPH stage in
    progress at its next progress event (within about 5 s) with its checkpoint written; the
    other stages and the report follow, then the KeyboardInterrupt is raised."""
    r = _pl.run_campaign(os.fspath(campaign), os.fspath(out), profile=profile, force=force,
                         threads=threads, device=device, progress=progress)
    r["summary"] = None
    if r["summary_path"] and os.path.exists(r["summary_path"]):
        with open(r["summary_path"], encoding="utf-8") as f:
            r["summary"] = json.load(f)
    return r
