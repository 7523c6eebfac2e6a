% Export the COMPleib 1.1 examples of order < 50 (examplevector.m's Exsmall) to JSON.
% Run in a folder holding COMPleib.m, examplevector.m and the .mat files:
%   octave-cli --no-gui --eval "compleib_export('out.json')"
function compleib_export(out)
  examplevector;
  names = cellstr(Exsmall);
  fid = fopen(out, 'w');
  fprintf(fid, '{\n');
  for i = 1:numel(names)
    name = strtrim(names{i});
    [A,B1,B,C1,C,D11,D12,D21] = COMPleib(name);
    fprintf(fid, ' "%s": {', name);
    write_matrix(fid, 'A', A); fprintf(fid, ', ');
    write_matrix(fid, 'B1', B1); fprintf(fid, ', ');
    write_matrix(fid, 'B2', B); fprintf(fid, ', ');
    write_matrix(fid, 'C1', C1); fprintf(fid, ', ');
    write_matrix(fid, 'C2', C); fprintf(fid, ', ');
    write_matrix(fid, 'D11', D11); fprintf(fid, ', ');
    write_matrix(fid, 'D12', D12); fprintf(fid, ', ');
    write_matrix(fid, 'D21', D21);
    if i < numel(names), fprintf(fid, '},\n'); else, fprintf(fid, '}\n'); end
  end
  fprintf(fid, '}\n');
  fclose(fid);
end

function write_matrix(fid, key, M)
  M = full(M);
  fprintf(fid, '"%s": {"shape": [%d, %d], "rows": [', key, rows(M), columns(M));
  for r = 1:rows(M)
    fprintf(fid, '[');
    fprintf(fid, '%s', strjoin(arrayfun(@(v) sprintf('%.17g', v), M(r, :), 'UniformOutput', false), ', '));
    fprintf(fid, ']');
    if r < rows(M), fprintf(fid, ', '); end
  end
  fprintf(fid, ']}');
end
