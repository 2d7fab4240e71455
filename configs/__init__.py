"""The shipped YAML configurations, installed as the package data of ``vivgym.configs``.

``envs/`` environment scenarios, ``agents/`` training specs, ``paper/`` the paper's parameter
sets (Figs. 2–17), ``systems/`` other parameter sets, ``main.yaml`` the main job. Read them
through :func:`vivgym.resources.resolve_config_path`, which also accepts a path of your own.
"""
