# The documentation site: `python3 tasks.py docs` (mkdocs build --strict into site/);
# tests/test_docs_site.py builds it with warnings as errors.
site_name: Flying-qualities certification workbench
site_description: Aircraft database, MIL-F-8785C / MIL-STD-1797A / Part 23 / Part 25 checks, compliance reports
docs_dir: docs
strict: true
exclude_docs: |
  /_hooks/
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
    - search.highlight
hooks:
  - docs/_hooks/validation.py
  - docs/_hooks/commands.py
  - docs/_hooks/examples.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            show_source: false
            show_root_heading: true
            members_order: source
            docstring_style: sphinx
markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: [.]
      check_paths: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Install: install.md
  - The aircraft file:
      - Reference: aircraft-file.md
      - Controls, engines, speeds and limits: aircraft-blocks.md
      - The embedded database: database.md
  - Augmentation:
      - Feedback loops (sas): sas.md
      - The pilot's command path: command-path.md
      - Equivalent systems and frequency-domain criteria: frequency-domain.md
      - Autopilot modes:
          - Modes and engage logic: modelogic.md
          - Longitudinal modes, flare, stick steering: vertical.md
          - Glideslope, localizer and heading (path signals, beams): paths.md
      - Digital loops: digital.md
      - Pilot in the loop: pilot.md
  - The flexible airplane:
      - Elastic derivatives, divergence, reversal: flexible.md
      - Planform files: planform.md
  - Commands:
      - All commands: commands.md
      - report: report.md
      - audit and history: audit.md
      - sweep: sweep.md
      - gain: gain.md
      - uncertainty: uncertainty.md
      - import-jsbsim: jsbsim.md
      - Dask clusters (--scheduler): dask.md
  - Requirements catalogue: catalogue.md
  - Results contracts:
      - The results document: results.md
      - Schemas: schemas.md
  - Methods:
      - Models and conventions: models.md
      - MIL-F-8785C verification record: mil-f-8785c-verification.md
      - MIL-STD-1797A frequency-domain sources: mil-std-1797a-frequency-domain.md
  - Validation:
      - Validation suite: validation.md
      - Tests and benchmarks: tests.md
  - Python API:
      - The API: api.md
      - Worked examples: examples.md
  - Python reference: reference.md
  - Architecture: architecture.md
