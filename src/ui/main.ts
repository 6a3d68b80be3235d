// Entry point of the browser app (placeholder until the app lands).
const app = document.getElementById('app');
if (app) app.textContent = 'Spacetime Control';
