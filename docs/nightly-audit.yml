# Nightly flying-qualities regression audit of the aircraft database (a GitHub Actions
# workflow: copy it to .github/workflows/nightly-audit.yml).
#
# Every night it re-evaluates every aircraft in aircraft_db/, compares every finding with the
# previous night's run in the results history (.workbench/history.sqlite, carried from night
# to night in the Actions cache), records tonight's run, and publishes the JUnit XML as test
# results and the HTML audit (with the compliance reports it links to) as an artifact.
# The job fails (workbench exit 1) when a finding got worse; exit 2 means unusable inputs.
name: nightly-audit

on:
  schedule:
    - cron: "0 2 * * *"  # 02:00 UTC every night
  workflow_dispatch: {}

permissions:
  contents: read
  checks: write  # the JUnit results appear as a check run

jobs:
  audit:
    runs-on: ubuntu-latest
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"

      - name: Install the workbench
        run: python -m pip install .

      - name: Restore the results history
        uses: actions/cache/restore@v4
        with:
          path: .workbench/history.sqlite
          key: results-history-${{ github.run_id }}
          restore-keys: results-history-

      - name: Seed the history (first night only)
        run: |
          if [ ! -f .workbench/history.sqlite ]; then
            for f in aircraft_db/*.yaml; do workbench check "$f" --record > /dev/null; done
          fi

      - name: Compliance reports (the audit links to them)
        run: workbench report --all --out reports --format html --quiet

      - name: Audit against last night
        run: >
          workbench audit --all --baseline last --record
          --junit reports/audit.xml --html reports/audit.html --json reports/audit.json

      - name: Save the results history
        if: always()
        uses: actions/cache/save@v4
        with:
          path: .workbench/history.sqlite
          key: results-history-${{ github.run_id }}

      - name: Publish the JUnit results
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: reports/audit.xml
          check_name: flying-qualities regression audit

      - name: Upload the HTML audit and the compliance reports
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: nightly-audit
          path: reports/
