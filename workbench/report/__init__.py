"""Renderers: the compliance report (HTML, PDF), its charts and input appendix, the
handout and index, the envelope (sweep) report."""
