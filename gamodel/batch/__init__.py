"""Many trials (``gamodel batch``): a TOML spec of trials -> a task graph on Dask's distributed
scheduler -> one ``gamodel track`` run folder per trial, a summary of them all.

``spec`` reads the TOML (levels session -> participant -> trial, globs) into validated
:class:`~gamodel.batch.jobs.Job` s; ``jobs`` turns one trial's options into the argv of
``gamodel track`` / ``gamodel fit-model`` and checks it with that command's own parser;
``state`` holds the resume keys; ``work`` is what a worker runs; ``cluster`` submits the graph
and follows it; ``summary`` writes summary.csv / .html.

May import gamodel.io, gamodel.kinematics (the packaged models), gamodel.evaluation (RMSE
against truth) and the commands a trial runs (gamodel.commands.track, .fit_model, .render). Dask and
tqdm are the optional ``[batch]`` extra, imported only here, lazily.
"""
