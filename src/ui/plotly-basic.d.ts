// Types for Plotly's partial bundle `plotly.js-basic-dist-min` (scatter, bar, pie), which ships none:
// its API is the full bundle's, so the types of `plotly.js-dist-min` (a dev dependency) are reused.
declare module 'plotly.js-basic-dist-min' {
  import Plotly from 'plotly.js-dist-min';
  export default Plotly;
}
